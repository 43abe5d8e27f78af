#include "perifrac/io/case_yaml_util.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "perifrac/core/error.hpp"

namespace perifrac::case_detail {

namespace {

// True if `target` is `node` or lies anywhere below it (keys included).
bool contains_node(const YAML::Node& node, const YAML::Node& target) {
  if (node.is(target)) return true;
  if (node.IsSequence()) {
    for (const auto& child : node)
      if (contains_node(child, target)) return true;
  } else if (node.IsMap()) {
    for (const auto& pair : node)
      if (contains_node(pair.first, target) || contains_node(pair.second, target)) return true;
  }
  return false;
}

}  // namespace

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Scalar: return fmt::format("'{}'", node.Scalar());
    default: return "nothing";
  }
}

namespace {

// Quoted scalars (and explicit !!str) are strings in YAML, even if they look
// like numbers; accepting "5" for a number would hide a mistake in the file.
bool is_quoted(const YAML::Node& node) {
  return node.Tag() == "!" || node.Tag() == "tag:yaml.org,2002:str";
}

// A scalar value must be present; `key:` with nothing after it is a mistake.
// Its (null) node's mark points at the next token, so report at the key.
void require_scalar(const CaseContext& ctx, const Entry& e, std::string_view expected) {
  if (!e.value.IsDefined() || e.value.IsNull())
    ctx.fail(e.key, e.path, fmt::format("missing value: expected {}", expected));
  if (!e.value.IsScalar())
    ctx.fail(e.value, e.path, fmt::format("expected {}, got {}", expected, describe(e.value)));
}

}  // namespace

void CaseContext::fail(const YAML::Node& where, const std::string& key,
                       const std::string& what) const {
  if (from_override(where)) throw InputError("--set", 0, 0, key, what);
  const YAML::Mark mark = where.Mark();
  throw InputError(file_, mark.line + 1, mark.column + 1, key, what);
}

SourceRef CaseContext::ref(const YAML::Node& where, const std::string& key) const {
  SourceRef ref;
  ref.key = key;
  if (!from_override(where)) {
    ref.line = where.Mark().line + 1;
    ref.column = where.Mark().column + 1;
  }
  return ref;
}

bool CaseContext::from_override(const YAML::Node& node) const {
  // Nodes created while applying --set (intermediate maps, new keys) have no mark.
  if (!node.IsDefined() || node.Mark().is_null()) return true;
  return std::any_of(overrides_.begin(), overrides_.end(),
                     [&](const YAML::Node& root) { return contains_node(root, node); });
}

MapView::MapView(const CaseContext& ctx, Entry self) : ctx_(&ctx), self_(std::move(self)) {
  if (self_.value.IsDefined() && !self_.value.IsNull() && !self_.value.IsMap())
    ctx.fail(self_.value, self_.path, fmt::format("expected a map, got {}", describe(self_.value)));
}

std::optional<Entry> MapView::get(std::string_view name) const {
  if (!self_.value.IsMap()) return std::nullopt;
  for (const auto& pair : self_.value) {
    if (pair.first.IsScalar() && pair.first.Scalar() == name) {
      std::string path = self_.path.empty() ? std::string(name)
                                            : fmt::format("{}.{}", self_.path, name);
      return Entry{pair.first, pair.second, std::move(path)};
    }
  }
  return std::nullopt;
}

Entry MapView::require(std::string_view name) const {
  if (auto e = get(name)) return *e;
  const std::string path =
      self_.path.empty() ? std::string(name) : fmt::format("{}.{}", self_.path, name);
  ctx_->fail(self_.key, path, fmt::format("missing required key '{}'", name));
}

bool is_null(const Entry& e) { return !e.value.IsDefined() || e.value.IsNull(); }

std::vector<Entry> list_items(const CaseContext& ctx, const Entry& list) {
  std::vector<Entry> items;
  if (is_null(list)) return items;
  if (!list.value.IsSequence())
    ctx.fail(list.value, list.path, fmt::format("expected a list, got {}", describe(list.value)));
  for (std::size_t i = 0; i < list.value.size(); ++i) {
    YAML::Node item = list.value[i];
    items.push_back(Entry{item, item, fmt::format("{}.{}", list.path, i)});
  }
  return items;
}

double get_number(const CaseContext& ctx, const Entry& e) {
  require_scalar(ctx, e, "a number");
  if (is_quoted(e.value))
    ctx.fail(e.value, e.path, fmt::format("expected a number, got the string \"{}\"", e.value.Scalar()));
  double value = 0;
  if (!YAML::convert<double>::decode(e.value, value))
    ctx.fail(e.value, e.path, fmt::format("expected a number, got {}", describe(e.value)));
  if (!std::isfinite(value))
    ctx.fail(e.value, e.path, fmt::format("expected a finite number, got {}", describe(e.value)));
  return value;
}

std::string leaf_name(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

double get_positive(const CaseContext& ctx, const Entry& e) {
  const double value = get_number(ctx, e);
  if (!(value > 0))
    ctx.fail(e.value, e.path, fmt::format("{} must be > 0, got {}", leaf_name(e.path), value));
  return value;
}

double get_non_negative(const CaseContext& ctx, const Entry& e) {
  const double value = get_number(ctx, e);
  if (value < 0)
    ctx.fail(e.value, e.path, fmt::format("{} must be >= 0, got {}", leaf_name(e.path), value));
  return value;
}

long get_integer(const CaseContext& ctx, const Entry& e) {
  require_scalar(ctx, e, "an integer");
  if (is_quoted(e.value))
    ctx.fail(e.value, e.path, fmt::format("expected an integer, got the string \"{}\"", e.value.Scalar()));
  long value = 0;
  if (YAML::convert<long>::decode(e.value, value)) return value;
  // Step counts are often written as 1e5; accept any number that is integral.
  double real = 0;
  if (YAML::convert<double>::decode(e.value, real) && std::isfinite(real) &&
      real == std::floor(real) && std::abs(real) < 9.0e18)
    return static_cast<long>(real);
  ctx.fail(e.value, e.path, fmt::format("expected an integer, got {}", describe(e.value)));
}

bool get_bool(const CaseContext& ctx, const Entry& e) {
  require_scalar(ctx, e, "true or false");
  bool value = false;
  if (is_quoted(e.value) || !YAML::convert<bool>::decode(e.value, value))
    ctx.fail(e.value, e.path, fmt::format("expected true or false, got {}", describe(e.value)));
  return value;
}

std::string get_string(const CaseContext& ctx, const Entry& e) {
  require_scalar(ctx, e, "a string");
  if (e.value.Scalar().empty()) ctx.fail(e.value, e.path, "expected a non-empty string");
  return e.value.Scalar();
}

Vec3 get_vector(const CaseContext& ctx, const Entry& e, int dimension) {
  const std::string shape = dimension == 2 ? "[x, y]" : "[x, y, z]";
  if (is_null(e)) ctx.fail(e.key, e.path, fmt::format("missing value: expected a vector {}", shape));
  if (!e.value.IsSequence())
    ctx.fail(e.value, e.path,
             fmt::format("expected a vector {} ({} components), got {}", shape, dimension,
                         describe(e.value)));
  if (e.value.size() != static_cast<std::size_t>(dimension))
    ctx.fail(e.value, e.path,
             fmt::format("expected a vector {} with {} components for dimension {}, got {}", shape,
                         dimension, dimension, e.value.size()));
  Vec3 v = Vec3::Zero();
  for (int i = 0; i < dimension; ++i) {
    YAML::Node item = e.value[static_cast<std::size_t>(i)];
    v[i] = get_number(ctx, Entry{item, item, fmt::format("{}.{}", e.path, i)});
  }
  return v;
}

std::size_t get_choice(const CaseContext& ctx, const Entry& e,
                       const std::vector<std::string>& choices, std::string_view what) {
  const std::string value = get_string(ctx, e);
  const auto it = std::find(choices.begin(), choices.end(), value);
  if (it != choices.end()) return static_cast<std::size_t>(it - choices.begin());
  ctx.fail(e.value, e.path,
           fmt::format("unknown {} '{}' (expected {}){}", what, value, join(choices, " | "),
                       suggestion(value, choices)));
}

int edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::string suggestion(std::string_view word, const std::vector<std::string>& candidates) {
  int best = 3;  // only suggest within distance 2
  const std::string* match = nullptr;
  for (const auto& c : candidates) {
    const int dist = edit_distance(word, c);
    // A distance as large as the word itself means no real resemblance ("ab" vs "xy").
    if (dist < best && dist < static_cast<int>(word.size())) {
      best = dist;
      match = &c;
    }
  }
  return match ? fmt::format("; did you mean '{}'?", *match) : std::string();
}

std::string join(const std::vector<std::string>& words, std::string_view separator) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i) out += separator;
    out += words[i];
  }
  return out;
}

std::string yaml_number(double value) {
  // fmt's default for doubles is the shortest text that parses back to the
  // same value, so nothing is lost and 0.001 stays 0.001.
  return fmt::format("{}", value);
}

std::string yaml_vector(const Vec3& v, int dimension) {
  std::vector<std::string> parts;
  for (int i = 0; i < dimension; ++i) parts.push_back(yaml_number(v[i]));
  return fmt::format("[{}]", join(parts, ", "));
}

std::string yaml_string(const std::string& value) {
  // Plain only for identifier-like words YAML would not read as anything else.
  static const std::vector<std::string> special = {"true", "false", "yes", "no", "on", "off",
                                                   "y", "n", "null", "~"};
  bool plain = !value.empty() && (std::isalpha(static_cast<unsigned char>(value[0])) || value[0] == '_');
  for (char c : value)
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
  std::string lower;
  for (char c : value) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (plain && std::find(special.begin(), special.end(), lower) == special.end()) return value;
  std::string out = "\"";
  for (char c : value) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      out += fmt::format("\\x{:02x}", u);
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace perifrac::case_detail
