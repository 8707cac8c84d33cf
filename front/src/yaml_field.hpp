// A YAML node of a scenario file with the dotted path that leads to it, and the readers of its
// scalar types: every message names the field ("scenario: time.T = 'x': ...").
#pragma once

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <set>
#include <string>

#include "ilc/core/text.hpp"
#include "ilc/core/types.hpp"
#include "ilc/io/csv.hpp"

namespace ilc::yaml_field {

inline const std::string kCoreTag = "tag:yaml.org,2002:";

// A tag as the user wrote it: !!str for the core schema's, !name for a local one.
inline std::string shown_tag(const std::string& tag) {
  if (tag.compare(0, kCoreTag.size(), kCoreTag) == 0) return "!!" + tag.substr(kCoreTag.size());
  return tag.empty() || tag[0] == '!' ? tag : "!<" + tag + ">";
}

// "byte 3 (0xff)" for messages: the text itself is not printable as UTF-8.
inline std::string bad_byte(const std::string& s, size_t offset) {
  static const char* hex = "0123456789abcdef";
  const auto c = static_cast<unsigned char>(s[offset]);
  return "byte " + std::to_string(offset) + " (0x" + hex[c >> 4] + hex[c & 15] + ")";
}

// A YAML node with the dotted path that leads to it, for messages.
struct Field {
  YAML::Node node;
  std::string path;

  [[noreturn]] void fail(const std::string& rule) const {
    throw InputError("scenario: " + path + ": " + rule);
  }
  [[noreturn]] void fail_value(const std::string& value, const std::string& rule) const {
    throw InputError("scenario: " + path + " = " + value + ": " + rule);
  }
  YAML::Node get(const std::string& key) const {
    const YAML::Node& c = node;  // const access never inserts
    return c[key];
  }
  bool has(const std::string& key) const {
    const YAML::Node n = get(key);
    return n.IsDefined() && !n.IsNull();
  }
  Field at(const std::string& key) const {
    Field f{get(key), path.empty() ? key : path + "." + key};
    if (!f.node.IsDefined() || f.node.IsNull()) f.fail("missing field");
    return f;
  }
  Field at(size_t i) const {
    const YAML::Node& c = node;
    return {c[i], path + "[" + std::to_string(i) + "]"};
  }

  void map_with(const std::set<std::string>& allowed) const {
    if (!node.IsMap()) fail("must be a mapping with keys " + join(allowed));
    std::set<std::string> seen;
    for (const auto& kv : node) {
      const std::string k = kv.first.as<std::string>();
      if (const size_t bad = invalid_utf8_offset(k); bad != std::string::npos)
        fail("a key is not valid UTF-8: " + bad_byte(k, bad) + " does not start a well-formed UTF-8 character");
      const std::string where = path.empty() ? k : path + "." + k;
      if (!allowed.count(k))
        throw InputError("scenario: " + where + ": unknown key (allowed here: " + join(allowed) + ")");
      if (!seen.insert(k).second)  // yaml-cpp keeps both; the first would silently win
        throw InputError("scenario: " + where + ": given twice");
    }
  }
  size_t seq() const {
    if (!node.IsSequence()) fail("must be a list");
    return node.size();
  }
  // Every text of a scenario goes into JSON outputs later, which hold only UTF-8.
  std::string str() const {
    if (!node.IsScalar()) fail("must be a single value");
    std::string s = node.as<std::string>();
    if (const size_t bad = invalid_utf8_offset(s); bad != std::string::npos)
      fail("not valid UTF-8: " + bad_byte(s, bad) + " of the text does not start a well-formed UTF-8 character "
           "(the scenario's texts go into JSON outputs, which hold only UTF-8)");
    return s;
  }
  // A plain (untagged, unquoted) YAML 1.2 core-schema decimal, or one tagged !!float / !!int.
  // .inf is read as infinite, for validate() to refuse with the field's rule; .nan is refused here.
  double num() const {
    if (!node.IsScalar()) fail("must be a number");
    const std::string s = node.as<std::string>();
    const std::string& tag = node.Tag();
    if (tag == "!")  // a quoted scalar (or one tagged '!'): YAML makes it a string
      fail_value("\"" + s + "\"", "a quoted value is a string: write the number without quotes");
    const bool int_tag = tag == kCoreTag + "int";
    if (tag != "?" && !int_tag && tag != kCoreTag + "float")
      fail_value(shown_tag(tag) + " " + s, "the tag " + shown_tag(tag) +
                                               " says it is not a number (only !!float and !!int do): write the "
                                               "number without a tag");
    static const std::set<std::string> nans{".nan", ".NaN", ".NAN", "nan", "NaN"};
    if (nans.count(s)) fail_value(s, "must be a finite number");
    static const std::set<std::string> infs{".inf", ".Inf", ".INF"};
    const bool sign = !s.empty() && (s[0] == '+' || s[0] == '-');
    if (infs.count(sign ? s.substr(1) : s)) return s[0] == '-' ? -HUGE_VAL : HUGE_VAL;
    double v = 0;
    const DecimalStatus status = parse_decimal(s, v);
    if (status != DecimalStatus::kOk) fail_value("'" + s + "'", decimal_problem(status));
    if (int_tag && s.find_first_of(".eE") != std::string::npos)
      fail_value("!!int " + s, "is tagged !!int but is not written as a whole number");
    return v;
  }
  // A whole number in [lo, hi], reported as the user wrote it. Digits alone are read exactly
  // (as a long, not through a double, which would round 2^53 + 1 to 2^53).
  long integer(long lo, long hi) const {
    const double v = num();
    const std::string s = str();
    const std::string range = "in " + std::to_string(lo) + ".." + std::to_string(hi);
    const char* b = s.data() + (s[0] == '+' ? 1 : 0);
    long exact = 0;
    const auto r = std::from_chars(b, s.data() + s.size(), exact);
    if (r.ec == std::errc() && r.ptr == s.data() + s.size()) {
      if (exact < lo || exact > hi) fail_value(s, "must be " + range);
      return exact;
    }
    if (v != std::floor(v)) fail_value(s, "must be a whole number " + range);
    if (v < static_cast<double>(lo) || v > static_cast<double>(hi)) fail_value(s, "must be " + range);
    return static_cast<long>(v);
  }
  Vec vec() const {
    const size_t n = seq();
    Vec v(static_cast<Eigen::Index>(n));
    for (size_t i = 0; i < n; ++i) v[static_cast<Eigen::Index>(i)] = at(i).num();
    return v;
  }
  std::string choice(const std::set<std::string>& allowed) const {
    const std::string s = str();
    if (!allowed.count(s)) fail_value("'" + s + "'", "must be one of " + join(allowed));
    return s;
  }
  static std::string join(const std::set<std::string>& s) {
    std::string r;
    for (const auto& x : s) r += (r.empty() ? "" : ", ") + x;
    return r;
  }
};

}  // namespace ilc::yaml_field
