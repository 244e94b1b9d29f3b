#pragma once
/// A small streaming JSON writer for run summaries: objects, arrays, numbers, strings, booleans,
/// Eigen vectors (as lists) and matrices (as lists of rows).
///
/// Numbers are printed with std::to_chars' shortest round-trip form, so the same values give the
/// same bytes on every run and parse back to the same doubles; NaN and ±∞ (which JSON lacks) are
/// written as null. The same interface as examples/common/json_writer.hpp (which it can replace),
/// plus `save()` through write_file_atomically. Off the control path: it allocates.
#include <Eigen/Core>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "conga/sim/atomic_file.hpp"

namespace conga::sim {

/// Appends the shortest text that parses back to x (nan / inf / -inf for non-finite values).
inline void append_number(std::string& out, double x) {
  char buffer[32];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, r.ptr);
}

class JsonWriter {
 public:
  JsonWriter& begin_object() { return open('{'); }
  JsonWriter& end_object() { return close('}'); }
  JsonWriter& begin_array() { return open('['); }
  JsonWriter& end_array() { return close(']'); }

  /// Starts a member of the enclosing object; follow it with a value (or begin_object/array).
  JsonWriter& key(std::string_view name) {
    if (stack_.empty() || stack_.back().bracket != '{' || after_key_)
      throw std::logic_error("conga::sim::JsonWriter: key '" + std::string(name) +
                             "' outside an object or after another key");
    separate();
    quote(name);
    out_ += ": ";
    after_key_ = true;
    return *this;
  }

  JsonWriter& value(double x) {
    separate_value();
    if (std::isfinite(x))
      append_number(out_, x);
    else
      out_ += "null";  // JSON has no NaN or Inf
    return *this;
  }
  JsonWriter& value(int x) { return value(static_cast<long long>(x)); }
  JsonWriter& value(long x) { return value(static_cast<long long>(x)); }
  JsonWriter& value(long long x) {
    separate_value();
    out_ += std::to_string(x);
    return *this;
  }
  JsonWriter& value(unsigned long x) { return value(static_cast<unsigned long long>(x)); }
  JsonWriter& value(unsigned long long x) {
    separate_value();
    out_ += std::to_string(x);
    return *this;
  }
  JsonWriter& value(bool x) {
    separate_value();
    out_ += x ? "true" : "false";
    return *this;
  }
  JsonWriter& value(std::string_view s) {
    separate_value();
    quote(s);
    return *this;
  }
  JsonWriter& value(const std::string& s) { return value(std::string_view(s)); }
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  /// A vector (one column) as a flat list, a matrix as a list of rows.
  template <class Derived>
  JsonWriter& value(const Eigen::MatrixBase<Derived>& m) {
    begin_array();
    if (m.cols() == 1) {
      for (Eigen::Index i = 0; i < m.rows(); ++i) value(static_cast<double>(m(i, 0)));
    } else {
      for (Eigen::Index r = 0; r < m.rows(); ++r) {
        begin_array();
        for (Eigen::Index c = 0; c < m.cols(); ++c) value(static_cast<double>(m(r, c)));
        end_array();
      }
    }
    return end_array();
  }

  /// key(name) followed by value(v).
  template <class V>
  JsonWriter& member(std::string_view name, const V& v) {
    key(name);
    return value(v);
  }

  /// True when every object and array has been closed and something was written.
  [[nodiscard]] bool complete() const noexcept { return stack_.empty() && !out_.empty(); }

  /// The document. Throws std::logic_error while an object or array is still open.
  [[nodiscard]] std::string str() const {
    if (!complete())
      throw std::logic_error("conga::sim::JsonWriter: the document is empty or not closed");
    return out_;
  }

  /// Writes the document and a final newline to `path` atomically (FileWriteError on failure).
  void save(const std::string& path) const { write_file_atomically(path, str() + "\n"); }

 private:
  struct Level {
    char bracket;
    bool first;
  };

  JsonWriter& open(char bracket) {
    separate_value();
    out_ += bracket;
    stack_.push_back({bracket, true});
    return *this;
  }
  JsonWriter& close(char bracket) {
    const char opening = bracket == '}' ? '{' : '[';
    if (stack_.empty() || stack_.back().bracket != opening || after_key_)
      throw std::logic_error(std::string("conga::sim::JsonWriter: unbalanced '") + bracket + "'");
    stack_.pop_back();
    out_ += bracket;
    return *this;
  }
  /// Before a value: inside an object a key must come first; at top level only one value.
  void separate_value() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (stack_.empty()) {
      if (!out_.empty()) throw std::logic_error("conga::sim::JsonWriter: a second top-level value");
      return;
    }
    if (stack_.back().bracket == '{')
      throw std::logic_error("conga::sim::JsonWriter: a value inside an object needs a key");
    separate();
  }
  void separate() {
    if (!stack_.back().first) out_ += ", ";
    stack_.back().first = false;
  }
  void quote(std::string_view s) {
    out_ += '"';
    for (const char c : s) {
      switch (c) {
        case '"':
          out_ += "\\\"";
          break;
        case '\\':
          out_ += "\\\\";
          break;
        case '\n':
          out_ += "\\n";
          break;
        case '\t':
          out_ += "\\t";
          break;
        case '\r':
          out_ += "\\r";
          break;
        default:
          if (static_cast<unsigned char>(c) < 0x20) {
            static constexpr char hex[] = "0123456789abcdef";
            out_ += "\\u00";
            out_ += hex[(c >> 4) & 0xf];
            out_ += hex[c & 0xf];
          } else {
            out_ += c;
          }
      }
    }
    out_ += '"';
  }

  std::string out_;
  std::vector<Level> stack_;
  bool after_key_ = false;
};

}  // namespace conga::sim
