// The scenario file's reader as a visitor of the field tables (ilc/core/fields.hpp):
// what a key is, is said once in its table; how YAML holds it, once here (the
// writer: yaml_text.hpp).
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <set>
#include <string>

#include "ilc/core/fields.hpp"
#include "yaml_field.hpp"

namespace ilc::yaml_field {

using fields::Choice;
using fields::Need;
using fields::Rule;
using fields::Size;

// The words of a choice, for Field::choice and messages.
template <class E, std::size_t N>
std::set<std::string> words(const Choice<E> (&names)[N]) {
  std::set<std::string> w;
  for (const Choice<E>& c : names) w.insert(c.name);
  return w;
}
template <class E, std::size_t N>
E value_of(const Choice<E> (&names)[N], const std::string& word) {
  for (const Choice<E>& c : names)
    if (word == c.name) return c.value;
  return names[0].value;  // unreachable: Field::choice admits only the words
}

// The keys a table names, for the unknown-key check.
struct KeyCollector {
  std::set<std::string> keys;
  template <class... A>
  void number(const char* k, A&&...) { keys.insert(k); }
  template <class... A>
  void integer(const char* k, A&&...) { keys.insert(k); }
  template <class... A>
  void choice(const char* k, A&&...) { keys.insert(k); }
  template <class... A>
  void choice_list(const char* k, A&&...) { keys.insert(k); }
  template <class... A>
  void text(const char* k, A&&...) { keys.insert(k); }
  template <class... A>
  void vector(const char* k, A&&...) { keys.insert(k); }
  template <class... A>
  void section(const char* k, A&&...) { keys.insert(k); }
  template <class... A>
  void structured(const char* k, A&&...) { keys.insert(k); }
};

// A structured key's own reader: (key, its field).
using ReadHook = std::function<void(const std::string&, const Field&)>;

// Reads a mapping into its section: unknown keys first, then every key of the table (a missing
// required one, a wrong type or a value out of a whole number's range named by its field).
class Reader {
 public:
  Reader(Field f, ReadHook hook) : f_(std::move(f)), hook_(std::move(hook)) {}

  template <class D>
  void number(const char* key, D& x, Need need, Rule, const char*) {
    if (present(key, need)) x = f_.at(key).num();
  }
  template <class I>
  void integer(const char* key, I& x, long lo, long hi, Need need, const char*) {
    if (present(key, need)) x = static_cast<I>(f_.at(key).integer(lo, hi));
  }
  template <class E, std::size_t N>
  void choice(const char* key, E& x, const Choice<E> (&names)[N], Need need, const char*) {
    if (present(key, need)) x = value_of(names, f_.at(key).choice(words(names)));
  }
  template <class L, class E, std::size_t N>
  void choice_list(const char* key, L& x, const Choice<E> (&names)[N], Size, Need need, const char*) {
    if (!present(key, need)) return;
    const Field list = f_.at(key);
    x.clear();
    for (size_t i = 0; i < list.seq(); ++i) x.push_back(value_of(names, list.at(i).choice(words(names))));
  }
  void text(const char* key, std::string& x, Need need, const char*) {
    if (present(key, need)) x = f_.at(key).str();
  }
  template <class L>
  void vector(const char* key, L& x, Size size, Rule, Need need, const char*) {
    if (!present(key, need)) return;
    const Field e = f_.at(key);
    if (need == Need::kOptionalOff && e.node.IsScalar() && e.str() == "off") {
      fields::assign(x, Vec());
      return;
    }
    const Vec v = e.vec();
    if (size == Size::kThree && v.size() != 3) e.fail("must have 3 entries (x, y, z)");
    fields::assign(x, v);
  }
  template <class F>
  void section(const char* key, Need need, const char*, F&& describe) {
    if (present(key, need)) read(f_.at(key), describe, hook_);
  }
  void structured(const char* key, Need need, const char*, const char*) {
    if (present(key, need)) hook_(key, f_.at(key));
  }

  // Reads the mapping f with the table `describe` (describe(visitor)).
  template <class F>
  static void read(const Field& f, F&& describe, const ReadHook& hook = {}) {
    KeyCollector keys;
    describe(keys);
    f.map_with(keys.keys);
    Reader r(f, hook);
    describe(r);
  }

 private:
  // A required key is read even when absent, so that Field::at names it as missing.
  bool present(const char* key, Need need) const { return need == Need::kRequired || f_.has(key); }
  Field f_;
  ReadHook hook_;
};

}  // namespace ilc::yaml_field
