// What the XML reader (xml_read.cpp), writer (xml_write.cpp) and the order of kept nodes
// (xml_kept.cpp) share (private to vmrd::core).
#pragma once

#include <pugixml.hpp>

#include <algorithm>
#include <string_view>
#include <vector>

#include "text.hpp"
#include "vmrd/types.hpp"

namespace vmrd::xml_detail {

// Whether text is XML white space only, without measuring it first.
inline bool only_xml_space(const char* s) {
  while (detail::is_xml_space(*s)) ++s;
  return *s == '\0';
}

inline bool only_xml_space(std::string_view s) {
  return std::all_of(s.begin(), s.end(), detail::is_xml_space);
}

// Comments, processing instructions, the declaration and the DOCTYPE are nodes of the model. The
// text before an element's first child node is stored as the element's value rather than as a
// node of its own (parse_embed_pcdata): the model's XmlElement::text.
inline constexpr unsigned kNodeOptions = pugi::parse_default | pugi::parse_embed_pcdata |
                                         pugi::parse_comments | pugi::parse_pi |
                                         pugi::parse_declaration | pugi::parse_doctype;
// A file is read without nodes for white space between elements: among known elements it is
// layout, and a node each would cost a third more time. Text of white space only that is all an
// element holds is kept (`<x> </x>`). As a fragment, so that pugixml keeps the text it would
// otherwise drop without a word outside the root element (which the reader then refuses).
inline constexpr unsigned kParseOptions =
    kNodeOptions | pugi::parse_ws_pcdata_single | pugi::parse_fragment;
// Inside an unknown element white space is content: one that holds other nodes is read again
// from its own bytes with every white space kept (Reader::to_node).
inline constexpr unsigned kVerbatimOptions = kNodeOptions | pugi::parse_ws_pcdata;

// ASCII letters compared without case.
inline bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return (x >= 'A' && x <= 'Z' ? x + 32 : x) == (y >= 'A' && y <= 'Z' ? y + 32 : y);
         });
}

inline constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

// The anchors of the nodes kept inside <bndbox> (in Object::extra) and <size> (in
// Annotation::extra) start with these.
inline constexpr std::string_view kBoxPrefix = "bndbox/";
inline constexpr std::string_view kSizePrefix = "size/";

// The model's node for `node` of a document pugixml has read from `text`, as the reader makes it
// (xml_read.cpp).
XmlElement node_of(std::string_view text, const pugi::xml_node& node);

// Kept nodes sorted (stably) in the order the writer writes them: those of an object
// (`in_object`) or of <annotation> (xml_kept.cpp).
void sort_in_write_order(std::vector<ExtraElement>& extra, bool in_object);

}  // namespace vmrd::xml_detail
