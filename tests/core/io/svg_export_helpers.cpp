#include "tests/core/io/svg_export_helpers.h"

#include <cctype>
#include <sstream>

namespace parkmap::test {

const Element* Element::find_id(const std::string& id) const {
  if (attr("id") == id) return this;
  for (const auto& c : children) {
    if (const Element* e = c->find_id(id)) return e;
  }
  return nullptr;
}

void Element::collect(const std::string& tag, std::vector<const Element*>& out) const {
  if (name == tag) out.push_back(this);
  for (const auto& c : children) c->collect(tag, out);
}

namespace {

std::string unescape(const std::string& s) {
  static const std::map<std::string, std::string> entities = {
      {"amp", "&"}, {"lt", "<"}, {"gt", ">"}, {"quot", "\""}, {"apos", "'"}};
  std::string r;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<') throw XmlError("bare '<' in text");
    if (s[i] != '&') {
      r += s[i];
      continue;
    }
    const size_t end = s.find(';', i);
    if (end == std::string::npos) throw XmlError("bare '&'");
    const auto it = entities.find(s.substr(i + 1, end - i - 1));
    if (it == entities.end()) throw XmlError("unknown entity " + s.substr(i, end - i + 1));
    r += it->second;
    i = end;
  }
  return r;
}

}  // namespace

std::unique_ptr<Element> parse_xml(const std::string& doc) {
  size_t i = 0;
  if (doc.rfind("<?xml", 0) == 0) i = doc.find("?>") + 2;
  std::unique_ptr<Element> root;
  Element* cur = nullptr;
  auto skip_ws = [&] {
    while (i < doc.size() && std::isspace(static_cast<unsigned char>(doc[i]))) ++i;
  };
  while (true) {
    const size_t lt = doc.find('<', i);
    const std::string text = doc.substr(i, lt == std::string::npos ? std::string::npos : lt - i);
    if (cur) {
      cur->text += unescape(text);
    } else if (text.find_first_not_of(" \t\r\n") != std::string::npos) {
      throw XmlError("text outside the root element");
    }
    if (lt == std::string::npos) break;
    i = lt + 1;
    if (doc.compare(i, 3, "!--") == 0) {
      i = doc.find("-->", i) + 3;
      continue;
    }
    if (doc[i] == '/') {
      const size_t gt = doc.find('>', i);
      const std::string name = doc.substr(i + 1, gt - i - 1);
      if (!cur || cur->name != name) throw XmlError("mismatched </" + name + ">");
      cur = const_cast<Element*>(cur->parent);
      i = gt + 1;
      continue;
    }
    auto e = std::make_unique<Element>();
    while (i < doc.size() &&
           (std::isalnum(static_cast<unsigned char>(doc[i])) || doc[i] == '-' || doc[i] == ':')) {
      e->name += doc[i++];
    }
    if (e->name.empty()) throw XmlError("empty tag name at " + std::to_string(i));
    bool self_closing = false;
    while (true) {
      skip_ws();
      if (doc.compare(i, 2, "/>") == 0) {
        self_closing = true;
        i += 2;
        break;
      }
      if (doc[i] == '>') {
        ++i;
        break;
      }
      const size_t eq = doc.find('=', i);
      const std::string key = doc.substr(i, eq - i);
      if (key.empty() || key.find_first_of(" <>\"") != std::string::npos) {
        throw XmlError("bad attribute in <" + e->name + ">");
      }
      if (doc[eq + 1] != '"') throw XmlError("unquoted attribute " + key);
      const size_t close = doc.find('"', eq + 2);
      if (!e->attrs.emplace(key, unescape(doc.substr(eq + 2, close - eq - 2))).second) {
        throw XmlError("duplicate attribute " + key);
      }
      i = close + 1;
    }
    Element* raw = e.get();
    e->parent = cur;
    if (cur) {
      cur->children.push_back(std::move(e));
    } else if (!root) {
      root = std::move(e);
    } else {
      throw XmlError("second root element <" + raw->name + ">");
    }
    if (!self_closing) cur = raw;
  }
  if (cur) throw XmlError("unclosed <" + cur->name + ">");
  if (!root) throw XmlError("no root element");
  return root;
}

std::vector<double> numbers(const std::string& s) {
  std::vector<double> r;
  std::string t = s;
  for (char& c : t) {
    if (c == ',' || c == '(' || c == ')') c = ' ';
  }
  std::istringstream in(t);
  std::string w;
  while (in >> w) {
    try {
      r.push_back(std::stod(w));
    } catch (const std::exception&) {
      // words such as "translate" and "rotate"
    }
  }
  return r;
}

}  // namespace parkmap::test
