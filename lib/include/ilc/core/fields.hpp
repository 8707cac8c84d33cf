/// \file
/// \brief The vocabulary of the scenario file's field tables.
///
/// Each section of a scenario file is written down once, as a function
/// `describe_<section>(v, section)` that names every key of the section to a visitor v, with its
/// type, rule and meaning. The file reader and writer (ilc/front), validate() and the key
/// reference (docs/guide/scenario-keys.md) are visitors of the same tables, so a key cannot be
/// read but not written, written but not checked, or checked but not documented. Each component
/// owns its sections: the core's in ilc/sim/scenario_fields.hpp, the tuner's and the identifier's
/// next to their specs.
///
/// A visitor has these members (T may be const: writers and checkers visit a const section):
/// - `number(key, double& x, Need, Rule, meaning)`
/// - `integer(key, I& x, long lo, long hi, Need, meaning)`, I: int, long, std::uint64_t
/// - `choice(key, E& x, const Choice<E> (&names)[N], Need, meaning)`
/// - `choice_list(key, std::vector<E>& x, names, Size, Need, meaning)`
/// - `text(key, std::string& x, Need, meaning)`
/// - `vector(key, V& x, Size, Rule, Need, meaning)`, V: Vec or Eigen::Vector3d
/// - `section(key, Need, meaning, describe)`: describe(visitor) for a mapping
/// - `structured(key, Need, type, meaning)`: read and written by its section's own code (lists
///   of mappings)
#pragma once

#include <cstddef>
#include <type_traits>
#include <vector>

#include "ilc/core/types.hpp"

namespace ilc::fields {

/// \brief Whether a key must be given.
enum class Need {
  kRequired,    ///< the key must be given
  kOptional,    ///< absent keeps the section's default
  kOptionalOff  ///< as kOptional, and the word `off` gives an empty list (a default that would
                ///< otherwise apply is switched off)
};

/// \brief What a number, or each entry of a list, must be on its own.
///
/// Rules between fields (t_h < T) stay in the section's validate() and are stated in the field's
/// meaning.
enum class Rule {
  kFinite,       ///< finite
  kPositive,     ///< positive: > 0
  kNonNegative,  ///< non-negative: >= 0
  kOpenUnit,     ///< in (0, 1)
  kHalfOpenUnit  ///< in (0, 1]
};

/// \brief How many entries a list has.
enum class Size {
  kAny,       ///< any number (at least one when required)
  kPerJoint,  ///< one per joint
  kThree      ///< three
};

/// \brief One word of a choice and the value it stands for.
/// \tparam E the value's type
template <class E>
struct Choice {
  const char* name;  ///< the word
  E value;  ///< the value it stands for
};

/// \brief The name of `value` among `names`.
/// \tparam E the value's type
/// \tparam N the number of words
/// \param names the words of the choice
/// \param value the value
/// \return its word; nullptr when it has none
template <class E, std::size_t N>
const char* name_of(const Choice<E> (&names)[N], const E& value) {
  for (const Choice<E>& c : names)
    if (c.value == value) return c.name;
  return nullptr;
}

/// \brief The rule as the key reference and the messages state it: "> 0", "in (0, 1]".
/// \param r the rule
/// \return its text
inline const char* rule_text(Rule r) {
  switch (r) {
    case Rule::kFinite: return "finite";
    case Rule::kPositive: return "> 0";
    case Rule::kNonNegative: return ">= 0";
    case Rule::kOpenUnit: return "in (0, 1)";
    case Rule::kHalfOpenUnit: return "in (0, 1]";
  }
  return "";
}

/// \brief Whether a finite v obeys r.
/// \param r the rule
/// \param v the number, finite
/// \return true when v obeys r
inline bool obeys(Rule r, double v) {
  switch (r) {
    case Rule::kFinite: return true;
    case Rule::kPositive: return v > 0;
    case Rule::kNonNegative: return v >= 0;
    case Rule::kOpenUnit: return v > 0 && v < 1;
    case Rule::kHalfOpenUnit: return v > 0 && v <= 1;
  }
  return false;
}

/// \brief A list field's entries as a Vec.
/// \tparam L Vec, Eigen::Vector3d or std::vector<double>, the types the sections keep lists in
/// \param x the list
/// \return its entries
template <class L>
Vec to_vec(const L& x) {
  Vec v(static_cast<Eigen::Index>(x.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = x[static_cast<decltype(x.size())>(i)];
  return v;
}
/// \brief A Vec stored into a list field.
/// \tparam L Vec, Eigen::Vector3d or std::vector<double>, the types the sections keep lists in
/// \param[out] x the list
/// \param v the entries
template <class L>
void assign(L& x, const Vec& v) {
  if constexpr (std::is_same_v<L, std::vector<double>>) x.assign(v.data(), v.data() + v.size());
  else x = v;
}

}  // namespace ilc::fields
