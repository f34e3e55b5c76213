#pragma once
// A tiny XML reader for tests: checks well-formedness (one root, balanced tags, quoted attributes,
// no "--" inside comments) and returns the element tree with attributes and the comments' text.
#include <cctype>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace automode::testing {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::vector<std::unique_ptr<XmlElement>> children;

  std::vector<const XmlElement*> all(const std::string& element_name) const {
    std::vector<const XmlElement*> out;
    for (const auto& c : children) {
      if (c->name == element_name) out.push_back(c.get());
      for (const XmlElement* d : c->all(element_name)) out.push_back(d);
    }
    return out;
  }
  const XmlElement* child(const std::string& element_name) const {
    for (const auto& c : children)
      if (c->name == element_name) return c.get();
    return nullptr;
  }
  std::string attr(const std::string& key) const {
    auto it = attributes.find(key);
    return it == attributes.end() ? std::string("<missing>") : it->second;
  }
};

struct XmlDocument {
  std::unique_ptr<XmlElement> root;
  std::vector<std::string> comments;
};

inline std::string xml_unescape(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') { out += s[i]; continue; }
    const size_t end = s.find(';', i);
    if (end == std::string::npos) throw std::runtime_error("bad entity");
    const std::string e = s.substr(i + 1, end - i - 1);
    if (e == "amp") out += '&';
    else if (e == "lt") out += '<';
    else if (e == "gt") out += '>';
    else if (e == "quot") out += '"';
    else if (e == "apos") out += '\'';
    else throw std::runtime_error("unknown entity &" + e + ";");
    i = end;
  }
  return out;
}

/// Throws std::runtime_error naming the byte offset when the text is not well-formed.
inline XmlDocument parse_xml(const std::string& text) {
  XmlDocument doc;
  std::vector<XmlElement*> stack;
  size_t i = 0;
  auto fail = [&](const std::string& why) { throw std::runtime_error(why + " at byte " + std::to_string(i)); };
  auto is_name = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == ':'; };
  while (i < text.size()) {
    if (text[i] != '<') {
      if (stack.empty() && !std::isspace(static_cast<unsigned char>(text[i]))) fail("text outside the root");
      ++i;
      continue;
    }
    if (text.compare(i, 4, "<!--") == 0) {
      const size_t end = text.find("-->", i + 4);
      if (end == std::string::npos) fail("unterminated comment");
      const std::string body = text.substr(i + 4, end - i - 4);
      if (body.find("--") != std::string::npos || (!body.empty() && body.back() == '-')) fail("\"--\" inside a comment");
      doc.comments.push_back(body);
      i = end + 3;
      continue;
    }
    if (text.compare(i, 2, "<?") == 0) {
      if (doc.root || !stack.empty()) fail("processing instruction after the root started");
      const size_t end = text.find("?>", i);
      if (end == std::string::npos) fail("unterminated <?");
      i = end + 2;
      continue;
    }
    if (text.compare(i, 2, "</") == 0) {
      size_t j = i + 2;
      while (j < text.size() && is_name(text[j])) ++j;
      const std::string name = text.substr(i + 2, j - i - 2);
      if (stack.empty() || stack.back()->name != name) fail("mismatched </" + name + ">");
      while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (j >= text.size() || text[j] != '>') fail("bad end tag");
      stack.pop_back();
      i = j + 1;
      continue;
    }
    size_t j = i + 1;
    while (j < text.size() && is_name(text[j])) ++j;
    auto element = std::make_unique<XmlElement>();
    element->name = text.substr(i + 1, j - i - 1);
    if (element->name.empty()) fail("empty element name");
    bool self_closing = false;
    while (true) {
      while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (j >= text.size()) fail("unterminated tag");
      if (text[j] == '>') { ++j; break; }
      if (text.compare(j, 2, "/>") == 0) { self_closing = true; j += 2; break; }
      size_t k = j;
      while (k < text.size() && is_name(text[k])) ++k;
      const std::string key = text.substr(j, k - j);
      if (key.empty() || k >= text.size() || text[k] != '=' || k + 1 >= text.size() || text[k + 1] != '"')
        fail("attribute without =\"…\"");
      const size_t end = text.find('"', k + 2);
      if (end == std::string::npos) fail("unterminated attribute");
      const std::string raw = text.substr(k + 2, end - k - 2);
      if (raw.find('<') != std::string::npos) fail("'<' in an attribute");
      if (element->attributes.count(key)) fail("duplicate attribute " + key);
      element->attributes[key] = xml_unescape(raw);
      j = end + 1;
    }
    XmlElement* raw_ptr = element.get();
    if (stack.empty()) {
      if (doc.root) fail("second root element");
      doc.root = std::move(element);
    } else {
      stack.back()->children.push_back(std::move(element));
    }
    if (!self_closing) stack.push_back(raw_ptr);
    i = j;
  }
  if (!stack.empty()) throw std::runtime_error("unclosed <" + stack.back()->name + ">");
  if (!doc.root) throw std::runtime_error("no root element");
  return doc;
}

/// the numbers of a comma-separated attribute value such as position="0,1.25,0.75"
inline std::vector<double> attribute_numbers(const std::string& csv) {
  std::vector<double> out;
  size_t start = 0;
  while (start <= csv.size()) {
    size_t end = csv.find(',', start);
    if (end == std::string::npos) end = csv.size();
    out.push_back(std::stod(csv.substr(start, end - start)));
    start = end + 1;
  }
  return out;
}

}  // namespace automode::testing
