#pragma once
/// A small JSON reader for the test fixtures (numbers, strings, arrays, objects, true/false/null).
/// Tests only: it throws std::runtime_error with the byte offset on malformed input.
#include <Eigen/Core>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace conga::test {

struct Json {
  enum class Kind { null, boolean, number, string, array, object } kind = Kind::null;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<Json> array;
  std::map<std::string, Json> object;

  const Json& operator[](const std::string& key) const {
    if (kind != Kind::object) throw std::runtime_error("json: not an object, looking for " + key);
    const auto it = object.find(key);
    if (it == object.end()) throw std::runtime_error("json: missing key " + key);
    return it->second;
  }
  const Json& operator[](std::size_t i) const {
    if (kind != Kind::array || i >= array.size()) throw std::runtime_error("json: bad index");
    return array[i];
  }
  double as_number() const {
    if (kind != Kind::number) throw std::runtime_error("json: not a number");
    return number;
  }
  Eigen::VectorXd as_vector() const {
    Eigen::VectorXd v(static_cast<Eigen::Index>(array.size()));
    for (std::size_t i = 0; i < array.size(); ++i)
      v[static_cast<Eigen::Index>(i)] = array[i].as_number();
    return v;
  }
  /// A list of rows.
  Eigen::MatrixXd as_matrix() const {
    const auto rows = static_cast<Eigen::Index>(array.size());
    const auto cols = rows ? static_cast<Eigen::Index>(array[0].array.size()) : 0;
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index r = 0; r < rows; ++r) {
      const Eigen::VectorXd row = array[static_cast<std::size_t>(r)].as_vector();
      if (row.size() != cols) throw std::runtime_error("json: ragged matrix");
      m.row(r) = row.transpose();
    }
    return m;
  }
};

namespace detail {
class JsonParser {
 public:
  explicit JsonParser(const std::string& text) : s_(text) {}
  Json parse() {
    Json j = value();
    skip();
    if (i_ != s_.size()) fail("trailing characters");
    return j;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("json: " + why + " at byte " + std::to_string(i_));
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  char peek() {
    skip();
    if (i_ >= s_.size()) fail("unexpected end");
    return s_[i_];
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(i_, w.size(), w) == 0) {
      i_ += w.size();
      return true;
    }
    return false;
  }
  std::string str() {
    expect('"');
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\') {
        ++i_;
        if (i_ >= s_.size()) fail("bad escape");
        const char e = s_[i_];
        if (e == 'u') {
          // Fixture strings are descriptions; keep the escape verbatim.
          out += "\\u";
        } else {
          out += (e == 'n' ? '\n' : e == 't' ? '\t' : e);
        }
        ++i_;
      } else {
        out += s_[i_++];
      }
    }
    if (i_ >= s_.size()) fail("unterminated string");
    ++i_;
    return out;
  }
  Json value() {
    Json j;
    const char c = peek();
    if (c == '{') {
      j.kind = Json::Kind::object;
      ++i_;
      if (peek() == '}') {
        ++i_;
        return j;
      }
      for (;;) {
        const std::string key = str();
        expect(':');
        j.object.emplace(key, value());
        if (peek() == ',') {
          ++i_;
          continue;
        }
        expect('}');
        return j;
      }
    }
    if (c == '[') {
      j.kind = Json::Kind::array;
      ++i_;
      if (peek() == ']') {
        ++i_;
        return j;
      }
      for (;;) {
        j.array.push_back(value());
        if (peek() == ',') {
          ++i_;
          continue;
        }
        expect(']');
        return j;
      }
    }
    if (c == '"') {
      j.kind = Json::Kind::string;
      j.string = str();
      return j;
    }
    if (literal("true")) {
      j.kind = Json::Kind::boolean;
      j.boolean = true;
      return j;
    }
    if (literal("false")) {
      j.kind = Json::Kind::boolean;
      return j;
    }
    if (literal("null")) return j;
    const char* begin = s_.c_str() + i_;
    char* end = nullptr;
    j.number = std::strtod(begin, &end);
    if (end == begin) fail("unexpected character");
    i_ += static_cast<std::size_t>(end - begin);
    j.kind = Json::Kind::number;
    return j;
  }
  const std::string& s_;
  std::size_t i_ = 0;
};
}  // namespace detail

inline Json parse_json(const std::string& text) {
  return detail::JsonParser(text).parse();
}

inline Json load_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_json(ss.str());
}

}  // namespace conga::test
