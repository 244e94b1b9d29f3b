#pragma once
// A small JSON writer for the example programs' --json output: objects, arrays, numbers (full
// double precision), strings, Eigen vectors and 4x4 matrices as lists of rows.
#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace conga::examples {

class JsonWriter {
 public:
  JsonWriter& begin_object() { return open('{'); }
  JsonWriter& end_object() { return close('}'); }
  JsonWriter& begin_array() { return open('['); }
  JsonWriter& end_array() { return close(']'); }

  /// Starts a member of the enclosing object; follow it with a value.
  JsonWriter& key(const std::string& name) {
    separate();
    out_ << quoted(name) << ": ";
    after_key_ = true;
    return *this;
  }
  JsonWriter& value(double x) {
    separate();
    if (!std::isfinite(x)) {
      out_ << "null";  // JSON has no NaN or Inf
    } else {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", x);
      out_ << buf;
    }
    return *this;
  }
  JsonWriter& value(int x) {
    separate();
    out_ << x;
    return *this;
  }
  JsonWriter& value(bool x) {
    separate();
    out_ << (x ? "true" : "false");
    return *this;
  }
  JsonWriter& value(const std::string& s) {
    separate();
    out_ << quoted(s);
    return *this;
  }
  JsonWriter& value(const char* s) { return value(std::string(s)); }
  template <class Derived>
  JsonWriter& value(const Eigen::MatrixBase<Derived>& m) {
    if (m.cols() == 1) {  // a vector as a flat list
      begin_array();
      for (Eigen::Index i = 0; i < m.rows(); ++i) value(static_cast<double>(m(i)));
      return end_array();
    }
    begin_array();  // a matrix as a list of rows
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      begin_array();
      for (Eigen::Index c = 0; c < m.cols(); ++c) value(static_cast<double>(m(r, c)));
      end_array();
    }
    return end_array();
  }
  template <class V>
  JsonWriter& member(const std::string& name, const V& v) {
    key(name);
    return value(v);
  }

  [[nodiscard]] std::string str() const { return out_.str(); }

  /// Writes the document to a file; throws with the path in the message when that fails.
  void save(const std::string& path) const {
    std::ofstream f(path);
    if (!f) throw std::runtime_error("cannot open '" + path + "' for writing");
    f << out_.str() << "\n";
    if (!f) throw std::runtime_error("failed writing '" + path + "'");
  }

 private:
  JsonWriter& open(char c) {
    separate();
    out_ << c;
    first_.push_back(true);
    return *this;
  }
  JsonWriter& close(char c) {
    first_.pop_back();
    out_ << c;
    return *this;
  }
  void separate() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (!first_.empty()) {
      if (!first_.back()) out_ << ", ";
      first_.back() = false;
    }
  }
  static std::string quoted(const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') q += '\\';
      q += c;
    }
    return q + "\"";
  }

  std::ostringstream out_;
  std::vector<bool> first_;
  bool after_key_ = false;
};

}  // namespace conga::examples
