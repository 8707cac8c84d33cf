// The scenario file's writer as a visitor of the field tables: YAML text, one key a line, lists
// and joint references on one line, every number in its shortest text that reads back to the
// same double, and with `comments` each key's meaning above it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>

#include "ilc/core/fields.hpp"
#include "ilc/io/csv.hpp"

namespace ilc::yaml_text {

using fields::Choice;
using fields::Need;
using fields::Rule;
using fields::Size;

inline std::string number(double v) {
  std::string s;
  append_number(s, v);  // std::to_chars: the shortest text that reads back exactly
  return s;
}
// A text as a YAML scalar, quoted when it must be (yaml-cpp decides).
inline std::string scalar(const std::string& s) {
  YAML::Emitter e;
  e << s;
  return e.c_str();
}
template <class L>
std::string list(const L& x) {
  std::string s = "[";
  for (size_t i = 0; i < static_cast<size_t>(x.size()); ++i)
    s += (i ? ", " : "") + number(x[static_cast<decltype(x.size())>(i)]);
  return s + "]";
}

// One line per key: `key: value`, as one list of "key: value" texts (FlowWriter joins them).
class Lines {
 public:
  template <class D>
  void number(const char* key, const D& x, Need, Rule, const char* m) { add(key, yaml_text::number(x), m); }
  template <class I>
  void integer(const char* key, const I& x, long, long, Need, const char* m) { add(key, std::to_string(x), m); }
  template <class E, std::size_t N>
  void choice(const char* key, const E& x, const Choice<E> (&names)[N], Need, const char* m) {
    add(key, fields::name_of(names, x), m);
  }
  template <class L, class E, std::size_t N>
  void choice_list(const char* key, const L& x, const Choice<E> (&names)[N], Size, Need, const char* m) {
    std::string s = "[";
    for (size_t i = 0; i < x.size(); ++i) s += (i ? ", " : "") + std::string(fields::name_of(names, static_cast<E>(x[i])));
    add(key, s + "]", m);
  }
  void text(const char* key, const std::string& x, Need need, const char* m) {
    if (need == Need::kRequired || !x.empty()) add(key, scalar(x), m);
  }
  template <class L>
  void vector(const char* key, const L& x, Size, Rule, Need need, const char* m) {
    if (x.size() > 0) add(key, list(x), m);
    else if (need == Need::kOptionalOff) add(key, "off", m);
  }

 protected:
  virtual void add(const std::string& key, const std::string& value, const char* meaning) = 0;
  ~Lines() = default;
};

// A section as an inline mapping, {type: sinusoid, amplitude: 0.3, ...}.
class FlowWriter final : public Lines {
 public:
  template <class F>
  static std::string write(F&& describe) {
    FlowWriter w;
    describe(w);
    return "{" + w.text_ + "}";
  }

 private:
  void add(const std::string& key, const std::string& value, const char*) override {
    text_ += (text_.empty() ? "" : ", ") + key + ": " + value;
  }
  std::string text_;
};

// A section as block lines at an indentation; structured keys go to the hook, which writes
// through raw().
class BlockWriter final : public Lines {
 public:
  using Hook = std::function<void(const std::string& key, BlockWriter&)>;
  BlockWriter(std::string& out, int indent, bool comments, Hook hook = {})
      : out_(out), pad_(static_cast<size_t>(indent), ' '), comments_(comments), hook_(std::move(hook)) {}

  template <class F>
  void section(const char* key, Need, const char* meaning, F&& describe) {
    comment(meaning);
    out_ += pad_ + key + ":\n";
    BlockWriter inner(out_, static_cast<int>(pad_.size()) + 2, comments_, hook_);
    describe(inner);
  }
  void structured(const char* key, Need, const char*, const char* meaning) {
    if (!hook_) return;
    std::string lines;  // the hook may write nothing (an absent list): then no comment either
    BlockWriter at(lines, static_cast<int>(pad_.size()), comments_, hook_);
    hook_(key, at);
    if (lines.empty()) return;
    if (pad_.empty()) out_ += "\n";  // a blank line before each top-level section
    comment(meaning);
    out_ += lines;
  }
  // A line as given, at this indentation (a hook's lists).
  void raw(const std::string& line) { out_ += pad_ + line + "\n"; }
  int indent() const { return static_cast<int>(pad_.size()); }
  bool comments() const { return comments_; }
  const Hook& hook() const { return hook_; }

  // Writes the section `describe` at `indent` into out.
  template <class F>
  static void write(std::string& out, int indent, bool comments, F&& describe, Hook hook = {}) {
    BlockWriter w(out, indent, comments, std::move(hook));
    describe(w);
  }

 private:
  void add(const std::string& key, const std::string& value, const char* meaning) override {
    comment(meaning);
    out_ += pad_ + key + ": " + value + "\n";
  }
  // The meaning as comment lines of at most about 100 characters.
  void comment(const char* meaning) {
    if (!comments_ || !meaning || !*meaning) return;
    std::string line = pad_ + "#";
    const std::string text = meaning;
    size_t i = 0;
    while (i < text.size()) {
      size_t j = text.find(' ', i);
      if (j == std::string::npos) j = text.size();
      const std::string word = text.substr(i, j - i);
      if (line.size() + 1 + word.size() > 100 && line.size() > pad_.size() + 1) {
        out_ += line + "\n";
        line = pad_ + "#";
      }
      line += " " + word;
      i = j + 1;
    }
    out_ += line + "\n";
  }
  std::string& out_;
  std::string pad_;
  bool comments_;
  Hook hook_;
};

}  // namespace ilc::yaml_text
