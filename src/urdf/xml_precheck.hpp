#pragma once
// Private to conga_urdf. TinyXML, which urdfdom parses with, recurses once per nesting level and
// overflows the stack on deeply nested input (about 10^5 levels with the default 8 MiB stack, far
// less under AddressSanitizer). This scan bounds the nesting depth before TinyXML sees the text.
#include <cstddef>
#include <string_view>

namespace conga::urdf::detail {

/// Deepest element nesting in `xml`, counting only up to `stop_above` + 1 (the scan stops there).
/// The count never falls below TinyXML's real recursion depth: every element start tag counts
/// as one level unless it ends in "/>"; comments and CDATA are skipped as TinyXML skips them;
/// declarations and unknown "<!"/"<?" tags end at their first '>' (TinyXML may end them later,
/// so nothing it sees as an element is skipped); inside a start tag, quoted attribute values may
/// hide a '>' exactly where TinyXML reads them as quoted (elsewhere TinyXML rejects a quote).
/// Malformed input is handled without reading past the end; it is TinyXML's job to reject it
/// afterwards.
[[nodiscard]] std::size_t element_depth(std::string_view xml, std::size_t stop_above) noexcept;

}  // namespace conga::urdf::detail
