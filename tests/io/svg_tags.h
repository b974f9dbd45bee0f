#pragma once
// A reader of the figures' SVG for tests: tags, elements by class, the scale an axis states.

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace workcell::test {

// The writer rounds every coordinate to 0.01 (kSvgDecimals): two rounded numbers and a linear
// map through two more are within a few hundredths of each other.
inline constexpr double kCoordinateTol = 0.03;

// One tag of the document: its name, its attributes (values as written, entities kept), whether
// it closes an element, and the text that follows it up to the next tag.
struct Tag {
  std::string name;
  std::map<std::string, std::string> attributes;
  bool closing = false;
  bool empty = false;  // <name .../>
  std::string text;

  std::string Attribute(const std::string& key) const {
    const auto it = attributes.find(key);
    return it == attributes.end() ? "" : it->second;
  }
  double Number(const std::string& key) const { return std::stod(attributes.at(key)); }
};

// A scanner for the writer's well-formed output (checked separately): no comments, no CDATA, no
// '>' inside attribute values (the writer escapes it). By hand, not std::regex, whose recursion
// overflows the stack on an attribute of thousands of characters.
inline std::vector<Tag> Tags(const std::string& doc) {
  std::vector<Tag> tags;
  std::size_t i = doc.find('<');
  while (i != std::string::npos) {
    const std::size_t end = doc.find('>', i);
    std::string body = doc.substr(i + 1, end - i - 1);
    Tag tag;
    if (!body.empty() && body[0] == '/') {
      tag.closing = true;
      body.erase(0, 1);
    }
    if (!body.empty() && body.back() == '/') {
      tag.empty = true;
      body.pop_back();
    }
    std::size_t k = body.find_first_of(" \n");
    tag.name = body.substr(0, k);
    // Attributes: ` name="value"`, values never holding a double quote.
    while (k != std::string::npos && k < body.size()) {
      const std::size_t eq = body.find("=\"", k);
      if (eq == std::string::npos) break;
      const std::size_t close = body.find('"', eq + 2);
      const std::size_t name_start = body.find_first_not_of(" \n", k);
      tag.attributes[body.substr(name_start, eq - name_start)] =
          body.substr(eq + 2, close - eq - 2);
      k = close + 1;
    }
    i = doc.find('<', end);
    tag.text = doc.substr(end + 1, (i == std::string::npos ? doc.size() : i) - end - 1);
    tags.push_back(std::move(tag));
  }
  return tags;
}

// The tags of every element of class `cls`, each with its content (for a <g>: up to its </g>).
inline std::vector<std::vector<Tag>> Elements(const std::vector<Tag>& tags,
                                              const std::string& cls) {
  std::vector<std::vector<Tag>> out;
  for (std::size_t k = 0; k < tags.size(); ++k) {
    if (tags[k].closing || tags[k].Attribute("class") != cls) continue;
    std::vector<Tag> element = {tags[k]};
    int depth = tags[k].empty ? 0 : 1;
    for (std::size_t m = k + 1; depth > 0 && m < tags.size(); ++m) {
      element.push_back(tags[m]);
      if (tags[m].closing) {
        --depth;
      } else if (!tags[m].empty) {
        ++depth;
      }
    }
    out.push_back(element);
  }
  return out;
}

inline int Count(const std::vector<Tag>& tags, const std::string& cls) {
  return static_cast<int>(Elements(tags, cls).size());
}

// An axis's scale as the figure states it: its ticks (value read from the label, SVG coordinate
// from the tick line) fitted by the line through the first and the last; the other ticks must
// lie on it.
struct Scale {
  double v0 = 0, c0 = 0, v1 = 1, c1 = 1;
  double operator()(double value) const { return c0 + (value - v0) / (v1 - v0) * (c1 - c0); }
};

inline Scale StatedScale(const std::vector<Tag>& panel, const std::string& tick_class) {
  std::vector<std::pair<double, double>> ticks;  // (value, coordinate)
  for (const std::vector<Tag>& tick : Elements(panel, tick_class)) {
    const Tag* line = nullptr;
    const Tag* text = nullptr;
    for (const Tag& t : tick) {
      if (t.name == "line") line = &t;
      if (t.name == "text" && !t.closing) text = &t;
    }
    EXPECT_TRUE(line != nullptr && text != nullptr) << tick_class;
    if (line == nullptr || text == nullptr) continue;
    std::string label = text->text;
    if (!label.empty() && label.back() == '%') label.pop_back();
    ticks.emplace_back(std::stod(label), line->Number(tick_class == "tick-y" ? "y1" : "x1"));
  }
  EXPECT_GE(ticks.size(), 2u) << tick_class;
  if (ticks.size() < 2) return {};
  const Scale scale{ticks.front().first, ticks.front().second, ticks.back().first,
                    ticks.back().second};
  for (const auto& [value, coordinate] : ticks) {
    EXPECT_NEAR(scale(value), coordinate, kCoordinateTol) << tick_class << " " << value;
  }
  return scale;
}

// The points of a polyline's points attribute ("x,y x,y ").
inline std::vector<std::pair<double, double>> Points(const Tag& polyline) {
  std::vector<std::pair<double, double>> out;
  std::istringstream in(polyline.Attribute("points"));
  double x = 0, y = 0;
  char comma = 0;
  while (in >> x >> comma >> y) {
    EXPECT_EQ(comma, ',');
    out.emplace_back(x, y);
  }
  return out;
}

}  // namespace workcell::test
