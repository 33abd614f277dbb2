#pragma once
// A deliberately small XML reader for the SVG export tests: elements, attributes, text, the
// prolog and comments. It rejects what an XML parser rejects in our output: unbalanced or
// mismatched tags, unquoted or duplicate attributes, bare '&' or '<' in text, more than one root.
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace parkmap::test {

struct Element {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::string text;
  std::vector<std::unique_ptr<Element>> children;
  const Element* parent = nullptr;

  std::string attr(const std::string& k) const {
    auto it = attrs.find(k);
    return it == attrs.end() ? "" : it->second;
  }
  // Depth-first search by id.
  const Element* find_id(const std::string& id) const;
  // Every element named `tag` in this subtree, document order.
  void collect(const std::string& tag, std::vector<const Element*>& out) const;
};

class XmlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::unique_ptr<Element> parse_xml(const std::string& doc);

// The numbers in an attribute such as "translate(1 2) rotate(3)" or "1,2 3,4", in order
// (words are skipped).
std::vector<double> numbers(const std::string& s);

}  // namespace parkmap::test
