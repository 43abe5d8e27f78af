#pragma once
// Private to the io layer: the typed rows of the parameter table (parameter_table.hpp).
// A Field binds one key of a section to the CaseSpec member it fills, so that the reader
// converts and bounds-checks it, the writer formats it and the table takes its default
// from a default-constructed struct, all from the one row. Keys whose value needs more
// than a conversion and a bound (regions, one-of choices, names) have no binding: their
// section reader reads them by hand, and the row still declares them for the schema,
// `perifrac keys` and the docs.
#include <fmt/format.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "perifrac/io/case_yaml_util.hpp"
#include "perifrac/io/parameter_table.hpp"

namespace perifrac::case_detail {

// The check a number or integer gets after its conversion. Each kind reproduces the
// message the reader has always given for it.
struct ParamBounds {
  enum class Kind {
    any,
    positive,      // > 0
    non_negative,  // >= 0
    at_least_one,  // >= 1
    unit,          // in (0, 1]
    open_unit,     // > 0, then < 1: in (0, 1)
  };
  Kind kind = Kind::any;
  // Replaces the standard "KEY must be ..., got V" (fmt pattern, {} is the value).
  std::string message = std::string();
  // Shown instead of the standard text where the section reader checks more by hand
  // (a range that depends on the horizon).
  std::string text = std::string();
};

std::string bounds_text(const ParamBounds& bounds);

// A choice stored as an enum or a bool: the index of the chosen word.
template <class S>
struct ChoiceAccess {
  int (*get)(const S&);
  void (*set)(S&, int);
};

// The ChoiceAccess of an enum member of S (the choice's index is the enumerator's value):
// enum_choice<&CouplingSpec::crack_feed>().
template <class T>
struct MemberOf;
template <class S, class E>
struct MemberOf<E S::*> {
  using Struct = S;
  using Type = E;
};
template <auto Member>
ChoiceAccess<typename MemberOf<decltype(Member)>::Struct> enum_choice() {
  using S = typename MemberOf<decltype(Member)>::Struct;
  using E = typename MemberOf<decltype(Member)>::Type;
  return {[](const S& s) { return static_cast<int>(s.*Member); },
          [](S& s, int i) { s.*Member = static_cast<E>(i); }};
}

// A number below the struct's own members (MaterialSpec::influence.alpha).
template <class S>
struct NumberAccess {
  double (*get)(const S&);
  void (*set)(S&, double);
};

template <class S>
using FieldAccess =
    std::variant<std::monostate, double S::*, long S::*, bool S::*, Vec3 S::*,
                 std::optional<double> S::*, std::optional<Vec3> S::*, ChoiceAccess<S>,
                 NumberAccess<S>>;

// The rows are written with designated initialisers. GCC 12 fails with an internal error
// on a std::vector member with a default initialiser here (and warns about omitted members
// without one), hence `choices` as one string and the explicit `= std::string()`.
template <class S>
struct Field {
  std::string key;  // below the section's entry; dotted for a nested map (inflow.region)
  ParamType type;
  FieldAccess<S> access;
  ParamBounds bounds;
  std::string doc;
  const char* choices = "";  // a choice's words, separated by |
  std::string choice_noun = std::string();  // "unknown NOUN 'x'" for a choice
  bool required = false;
  // For a default that is no value of S alone: conditional ("required for fluid_front"),
  // or derived, where {} stands for the member's default ("{} × spacing": 3 × spacing).
  std::string default_text = std::string();
};

template <class S>
struct Section {
  std::string heading;  // of docs/case-file.md
  std::string entry;    // path of one entry: "fluids.N", "materials.NAME", "" (top level)
  std::vector<Field<S>> fields;

  const Field<S>& field(std::string_view key) const {
    for (const Field<S>& f : fields)
      if (f.key == key) return f;
    throw std::logic_error(fmt::format("parameter table: no key '{}' in {}", key, heading));
  }
};

// A contact distance below this many spacings is almost surely a length in metres
// written where a multiple of the spacing is expected (the reader's check, the table's text).
inline constexpr double kMinContactDistance = 0.1;

// The sections (parameter_table_*.cpp), in the schema's order.
const Section<CaseSpec>& top_params();             // dimension, thickness
const Section<CaseSpec>& discretization_params();
const Section<MaterialSpec>& material_params();
const Section<BodySpec>& body_params();
const Section<PrecrackSpec>& precrack_params();
const Section<BoundarySpec>& boundary_params();
const Section<SymmetryPlaneSpec>& symmetry_params();
const Section<CaseSpec>& load_params();            // gravity, damping
const Section<ProbeSpec>& probe_params();
const Section<ApertureSpec>& aperture_params();
const Section<FluidSpec>& fluid_params();
const Section<InflowSpec>& inflow_params();        // fluids.N.inflow
const Section<CouplingSpec>& coupling_params();
const Section<ContactSpec>& contact_params();
const Section<InSituSpec>& in_situ_params();
const Section<TimeSpec>& time_params();
const Section<OutputSpec>& output_params();

// The words of a choice ("a|b" -> {a, b}).
std::vector<std::string> choice_words(const char* choices);

// A number or integer of the file, checked against `bounds` (fails at the value).
double read_number(const CaseContext& ctx, const Entry& e, const ParamBounds& bounds);
long read_integer(const CaseContext& ctx, const Entry& e, const ParamBounds& bounds);

// Converts `e` as `field` says and stores it in `obj` (a field with no binding is a
// logic error: its section reads it by hand).
template <class S>
void set_field(const CaseContext& ctx, const Entry& e, const Field<S>& field, S& obj,
               int dimension) {
  std::visit(
      [&](const auto& access) {
        using A = std::decay_t<decltype(access)>;
        if constexpr (std::is_same_v<A, std::monostate>)
          throw std::logic_error(fmt::format("parameter '{}' is read by hand", field.key));
        else if constexpr (std::is_same_v<A, double S::*>)
          obj.*access = read_number(ctx, e, field.bounds);
        else if constexpr (std::is_same_v<A, std::optional<double> S::*>)
          obj.*access = read_number(ctx, e, field.bounds);
        else if constexpr (std::is_same_v<A, NumberAccess<S>>)
          access.set(obj, read_number(ctx, e, field.bounds));
        else if constexpr (std::is_same_v<A, long S::*>)
          obj.*access = read_integer(ctx, e, field.bounds);
        else if constexpr (std::is_same_v<A, bool S::*>)
          obj.*access = get_bool(ctx, e);
        else if constexpr (std::is_same_v<A, Vec3 S::*>)
          obj.*access = get_vector(ctx, e, dimension);
        else if constexpr (std::is_same_v<A, std::optional<Vec3> S::*>)
          obj.*access = get_vector(ctx, e, dimension);
        else
          access.set(obj, static_cast<int>(get_choice(ctx, e, choice_words(field.choices),
                                                      field.choice_noun)));
      },
      field.access);
}

// The value of a bound field in the resolved case's form ("" for an unset optional).
template <class S>
std::string field_value(const Field<S>& field, const S& obj, int dimension) {
  return std::visit(
      [&](const auto& access) -> std::string {
        using A = std::decay_t<decltype(access)>;
        if constexpr (std::is_same_v<A, std::monostate>)
          throw std::logic_error(fmt::format("parameter '{}' is written by hand", field.key));
        else if constexpr (std::is_same_v<A, double S::*>)
          return yaml_number(obj.*access);
        else if constexpr (std::is_same_v<A, std::optional<double> S::*>)
          return obj.*access ? yaml_number(*(obj.*access)) : std::string();
        else if constexpr (std::is_same_v<A, NumberAccess<S>>)
          return yaml_number(access.get(obj));
        else if constexpr (std::is_same_v<A, long S::*>)
          return fmt::format("{}", obj.*access);
        else if constexpr (std::is_same_v<A, bool S::*>)
          return fmt::format("{}", obj.*access);
        else if constexpr (std::is_same_v<A, Vec3 S::*>)
          return yaml_vector(obj.*access, dimension);
        else if constexpr (std::is_same_v<A, std::optional<Vec3> S::*>)
          return obj.*access ? yaml_vector(*(obj.*access), dimension) : std::string();
        else
          return choice_words(field.choices).at(static_cast<std::size_t>(access.get(obj)));
      },
      field.access);
}

// Reads `key` of `section` from the map `m` into `obj` if present (required: or fails
// "missing required key"); returns the entry for the section's cross-checks.
template <class S>
std::optional<Entry> read_field(const CaseContext& ctx, const MapView& m,
                                const Section<S>& section, std::string_view key, S& obj,
                                int dimension = 3) {
  const Field<S>& field = section.field(key);
  std::optional<Entry> e = field.required ? std::optional<Entry>(m.require(key)) : m.get(key);
  if (e) set_field(ctx, *e, field, obj, dimension);
  return e;
}

// "key: value" for the resolved case.
template <class S>
std::string field_line(const Section<S>& section, std::string_view key, const S& obj,
                       int dimension = 3) {
  return fmt::format("{}: {}", key, field_value(section.field(key), obj, dimension));
}

// A default-constructed S: the defaults of its members. Out of line, because inlined into
// section_info GCC's -Warray-bounds sees every alternative of a FieldAccess applied to a
// struct smaller than the member type, although the variant never holds those.
template <class S>
[[gnu::noinline]] const S& default_of() {
  static const S defaults{};
  return defaults;
}

// The rows of a section as `perifrac keys` shows them, defaults from S{}.
template <class S>
std::vector<ParamInfo> section_info(const Section<S>& section, const std::string& key_prefix = "") {
  std::vector<ParamInfo> out;
  const S& defaults = default_of<S>();
  for (const Field<S>& f : section.fields) {
    ParamInfo info;
    info.key = key_prefix.empty() ? f.key : key_prefix + "." + f.key;
    info.section = section.heading;
    info.path = section.entry.empty() ? f.key : section.entry + "." + f.key;
    info.type = f.type;
    info.choices = choice_words(f.choices);
    info.bounds_text = bounds_text(f.bounds);
    info.doc = f.doc;
    const std::size_t value_at = f.default_text.find("{}");
    if (value_at != std::string::npos)
      info.default_text = f.default_text.substr(0, value_at) + field_value(f, defaults, 3) +
                          f.default_text.substr(value_at + 2);
    else if (!f.default_text.empty())
      info.default_text = f.default_text;
    else if (f.required)
      info.default_text = "required";
    else if (std::holds_alternative<std::monostate>(f.access))
      info.default_text = "not set";
    else if (std::holds_alternative<Vec3 S::*>(f.access) &&
             (defaults.*std::get<Vec3 S::*>(f.access)).isZero())
      info.default_text = "0";  // in any dimension
    else {
      info.default_text = field_value(f, defaults, 3);
      if (info.default_text.empty()) info.default_text = "not set";
    }
    // 1e-06 as people write it: 1e-6.
    for (const char* padded : {"e-0", "e+0"})
      if (const std::size_t at = info.default_text.find(padded); at != std::string::npos)
        info.default_text.erase(at + 2, 1);
    out.push_back(std::move(info));
  }
  return out;
}

}  // namespace perifrac::case_detail
