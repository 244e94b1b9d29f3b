#include "xml_precheck.hpp"

namespace conga::urdf::detail {
namespace {

// Position just past the first occurrence of `token` at or after `from`, or npos.
std::size_t skip_past(std::string_view xml, std::size_t from, std::string_view token) noexcept {
  const std::size_t at = xml.find(token, from);
  return at == std::string_view::npos ? std::string_view::npos : at + token.size();
}

}  // namespace

std::size_t element_depth(std::string_view xml, std::size_t stop_above) noexcept {
  std::size_t depth = 0;
  std::size_t deepest = 0;
  std::size_t i = 0;
  while (i < xml.size()) {
    const std::size_t open = xml.find('<', i);
    if (open == std::string_view::npos) break;
    const std::string_view rest = xml.substr(open);
    std::size_t next = std::string_view::npos;
    if (rest.starts_with("<!--")) {
      next = skip_past(xml, open + 4, "-->");
    } else if (rest.starts_with("<![CDATA[")) {
      next = skip_past(xml, open + 9, "]]>");
    } else if (rest.starts_with("<?") || rest.starts_with("<!")) {
      // A declaration or an unknown tag. TinyXML ends some of these at a later '>' than the
      // first one; stopping at the first is the cautious choice, as everything after it is
      // scanned again.
      next = skip_past(xml, open + 2, ">");
    } else if (rest.starts_with("</")) {
      if (depth > 0) --depth;
      next = skip_past(xml, open + 2, ">");
    } else {
      // A start tag: find its closing '>' outside quotes, then see whether it is "/>".
      // Counting before the tag is complete keeps the estimate an over-estimate: TinyXML also
      // opens an element for a start tag it never finishes.
      std::size_t j = open + 1;
      char quote = 0;
      bool self_closing = false;
      bool closed = false;
      for (; j < xml.size(); ++j) {
        const char c = xml[j];
        if (quote != 0) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          self_closing = xml[j - 1] == '/';
          closed = true;
          break;
        } else if (c == '<') {
          break;  // a new tag starts inside this one: let the outer loop count it
        }
      }
      if (!self_closing) {
        ++depth;
        if (depth > deepest) deepest = depth;
        if (deepest > stop_above) return deepest;
      }
      next = closed ? j + 1 : j;
    }
    if (next == std::string_view::npos) break;
    i = next;
  }
  return deepest;
}

}  // namespace conga::urdf::detail
