/// \file
/// \brief The checks behind every validate() of a scenario file's sections (the scenario's own,
/// the tuner's, the identifier's), so their messages read alike:
/// `scenario: <field> = <value>: <rule>`.
#pragma once

#include <string>

#include "ilc/core/fields.hpp"
#include "ilc/core/types.hpp"

namespace ilc::checks {

/// \brief Throws InputError `scenario: field = value: rule`, the value in its shortest exact text.
/// \param field the field's name
/// \param value its value
/// \param rule the rule it breaks
[[noreturn]] void fail(const std::string& field, double value, const std::string& rule);
/// \brief Fails unless v is finite.
/// \param field the field's name
/// \param v its value
void finite(const std::string& field, double v);
/// \brief Fails unless v is finite and > 0.
/// \param field the field's name
/// \param v its value
void positive(const std::string& field, double v);
/// \brief Throws InputError unless the list has `got` entries where n are due.
/// \param field the field's name
/// \param got its number of entries
/// \param n the number due
/// \param what says what the count is, e.g. "one per joint"
void length(const std::string& field, Eigen::Index got, int n, const std::string& what = "one per joint");

/// \brief Applies the rules of a field table (ilc/core/fields.hpp) to a section.
///
/// Each number's rule, each list's length and entries, each whole number's range, each choice
/// among its words. The rules between fields are the section's validate()'s own, after this.
class FieldValidator {
 public:
  /// \brief A validator of one section.
  /// \param prefix names the section in messages ("time.")
  /// \param joints the arm's number of joints
  FieldValidator(std::string prefix, int joints) : prefix_(std::move(prefix)), joints_(joints) {}

  /// \brief A number: finite and obeying its rule.
  /// \tparam D the number's type
  /// \param key the key
  /// \param x the value
  /// \param rule its rule
  template <class D>
  void number(const char* key, const D& x, fields::Need, fields::Rule rule, const char*) const {
    check(prefix_ + key, x, rule);
  }
  /// \brief A whole number: in lo..hi.
  /// \tparam I int, long or std::uint64_t
  /// \param key the key
  /// \param x the value
  /// \param lo the least value allowed
  /// \param hi the largest value allowed
  template <class I>
  void integer(const char* key, const I& x, long lo, long hi, fields::Need, const char*) const {
    const auto v = static_cast<long double>(x);  // I may be unsigned
    if (v < lo || v > hi)  // the value as a whole number: a double would round 2^53 + 1
      throw InputError("scenario: " + prefix_ + key + " = " + std::to_string(x) + ": must be in " +
                       std::to_string(lo) + ".." + std::to_string(hi));
  }
  /// \brief A choice: one of its words.
  /// \tparam E the value's type
  /// \tparam N the number of words
  /// \param key the key
  /// \param x the value
  /// \param names the words
  template <class E, std::size_t N>
  void choice(const char* key, const E& x, const fields::Choice<E> (&names)[N], fields::Need, const char*) const {
    if (!fields::name_of(names, x)) throw InputError("scenario: " + prefix_ + key + ": not one of its words");
  }
  /// \brief A list of choices: its length.
  /// \tparam L the list's type
  /// \tparam E the value's type
  /// \tparam N the number of words
  /// \param key the key
  /// \param x the list
  /// \param size its size
  template <class L, class E, std::size_t N>
  void choice_list(const char* key, const L& x, const fields::Choice<E> (&)[N], fields::Size size, fields::Need,
                   const char*) const {
    count(prefix_ + key, static_cast<Eigen::Index>(x.size()), size);
  }
  /// \brief A text: no rule.
  void text(const char*, const std::string&, fields::Need, const char*) const {}
  /// \brief A list of numbers: its length and each entry's rule; an absent optional list passes.
  /// \tparam L the list's type
  /// \param key the key
  /// \param x the list
  /// \param size its size
  /// \param rule each entry's rule
  /// \param need whether it must be given
  template <class L>
  void vector(const char* key, const L& x, fields::Size size, fields::Rule rule, fields::Need need,
              const char*) const {
    const std::string field = prefix_ + key;
    const auto n = static_cast<Eigen::Index>(x.size());
    if (n == 0 && need != fields::Need::kRequired) return;  // absent
    count(field, n, size);
    for (Eigen::Index i = 0; i < n; ++i)
      check(field + "[" + std::to_string(i) + "]", x[static_cast<decltype(x.size())>(i)], rule);
  }
  /// \brief A mapping: its own fields, named in messages as key.field.
  /// \tparam F callable as describe(visitor)
  /// \param key the key
  /// \param describe names the mapping's fields to a visitor
  template <class F>
  void section(const char* key, fields::Need, const char*, F&& describe) const {
    FieldValidator inner(prefix_ + key + ".", joints_);
    describe(inner);
  }
  /// \brief A structured field: checked by its section's validate().
  void structured(const char*, fields::Need, const char*, const char*) const {}

 private:
  static void check(const std::string& field, double v, fields::Rule rule) {
    finite(field, v);
    if (!fields::obeys(rule, v)) fail(field, v, std::string("must be ") + fields::rule_text(rule));
  }
  void count(const std::string& field, Eigen::Index n, fields::Size size) const {
    if (size == fields::Size::kPerJoint) length(field, n, joints_);
    if (size == fields::Size::kThree) length(field, n, 3, "3 entries (x, y, z)");
    if (size == fields::Size::kAny && n == 0)
      throw InputError("scenario: " + field + " is empty: needs at least one entry");
  }
  std::string prefix_;
  int joints_;
};

}  // namespace ilc::checks
