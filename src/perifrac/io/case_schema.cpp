#include "perifrac/io/case_schema.hpp"

#include <fmt/format.h>

#include <charconv>
#include <deque>
#include <map>

#include "perifrac/core/error.hpp"
#include "perifrac/io/parameter_table.hpp"

namespace perifrac::case_detail {

namespace {

// Every schema node lives here, at a fixed address, so they can point at each other (a
// region contains regions). The tree is the parameter table's paths (parameter_table.hpp):
// a key is allowed exactly where the table declares one, so the keys the reader accepts,
// the keys it writes and the keys `perifrac keys` lists cannot drift apart. What is said
// about a node when the file is wrong (its noun and expected shape) is declared here.
class SchemaStore {
 public:
  SchemaStore() {
    region_.kind = SchemaNode::Kind::map;
    region_list_.kind = SchemaNode::Kind::list;
    region_list_.element = &region_;
    region_list_.expected = "a list of regions";
    root_.kind = SchemaNode::Kind::map;
    at_[""] = &root_;
    at_["REGION"] = &region_;
    for (const ParamInfo& p : parameter_list()) add(p);
    decorate("", "key", "a map of top-level keys (dimension, discretization, materials, ...)");
    decorate("materials", "key", "a map of material name to material");
    decorate("regions", "key", "a map of region name to region");
    decorate("bodies", "key", "a list of bodies");
    decorate("precracks", "key", "a list of precracks");
    decorate("precracks.N", "precrack type", "a map");
    decorate("boundary_conditions", "key", "a list of boundary conditions");
    decorate("boundary_conditions.N.velocity", "component",
             "a map of component to value, such as {y: 0.01}");
    decorate("symmetry_planes", "key", "a list of symmetry planes");
    decorate("probes", "key", "a list of probes");
    decorate("apertures", "key", "a list of aperture outputs");
    decorate("fluids", "key", "a list of fluids");
    decorate("REGION", "region type",
             "a region (a map such as {box: {...}}, or the name of an entry of regions)");
    region_.allow_scalar = true;
  }
  SchemaStore(const SchemaStore&) = delete;
  SchemaStore& operator=(const SchemaStore&) = delete;

  const SchemaNode& root() const { return root_; }

 private:
  // Walks the path, creating maps, lists (an N below) and dicts (a NAME below) on the way.
  void add(const ParamInfo& p) {
    std::vector<std::string> parts;
    for (std::size_t start = 0;;) {
      const std::size_t dot = p.path.find('.', start);
      parts.push_back(p.path.substr(start, dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    std::size_t first = parts[0] == "REGION" ? 1 : 0;
    std::string prefix = first ? "REGION" : "";
    for (std::size_t i = first; i < parts.size(); ++i) {
      SchemaNode& parent = *at_.at(prefix);
      const std::string& part = parts[i];
      const SchemaNode** slot = nullptr;
      if (part == "N" || part == "NAME") {
        slot = &parent.element;
      } else {
        if (!parent.child(part)) parent.keys.emplace_back(part, nullptr);
        for (auto& entry : parent.keys)
          if (entry.first == part) slot = &entry.second;
      }
      prefix = prefix.empty() ? part : prefix + "." + part;
      if (i + 1 == parts.size()) {
        *slot = p.type == ParamType::region        ? &region_
                : p.type == ParamType::region_list ? &region_list_
                                                   : &leaf_;
        break;
      }
      if (!*slot) {
        const std::string& next = parts[i + 1];
        nodes_.emplace_back();
        nodes_.back().kind = next == "N"      ? SchemaNode::Kind::list
                             : next == "NAME" ? SchemaNode::Kind::dict
                                              : SchemaNode::Kind::map;
        *slot = &nodes_.back();
        at_[prefix] = &nodes_.back();
      }
    }
  }

  void decorate(const std::string& path, std::string noun, std::string expected) {
    SchemaNode& node = *at_.at(path);
    node.noun = std::move(noun);
    node.expected = std::move(expected);
  }

  SchemaNode leaf_, region_, region_list_, root_;
  std::deque<SchemaNode> nodes_;  // the table's maps and lists; a deque keeps addresses
  std::map<std::string, SchemaNode*> at_;  // node of each path prefix
};

std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : fmt::format("{}.{}", parent, key);
}

[[noreturn]] void unknown_key(const CaseContext& ctx, const YAML::Node& where,
                              const SchemaNode& schema, const std::string& key,
                              const std::string& path) {
  const std::vector<std::string> names = schema.key_names();
  std::string hint = suggestion(key, names);
  if (hint.empty()) hint = fmt::format(" (allowed: {})", join(names, ", "));
  ctx.fail(where, path, fmt::format("unknown {} '{}'{}", schema.noun, key, hint));
}

void check_node(const CaseContext& ctx, const Entry& e, const SchemaNode& schema) {
  using Kind = SchemaNode::Kind;
  if (schema.kind == Kind::leaf || is_null(e)) return;  // null containers read as empty
  if (schema.kind == Kind::list) {
    if (!e.value.IsSequence())
      ctx.fail(e.value, e.path, fmt::format("expected {}, got {}", schema.expected, describe(e.value)));
    for (const Entry& item : list_items(ctx, e)) check_node(ctx, item, *schema.element);
    return;
  }
  if (!e.value.IsMap()) {
    if (schema.allow_scalar && e.value.IsScalar()) return;
    ctx.fail(e.value, e.path, fmt::format("expected {}, got {}", schema.expected, describe(e.value)));
  }
  std::map<std::string, int> seen;  // key -> line of its first occurrence
  for (const auto& pair : e.value) {
    if (!pair.first.IsScalar() || pair.first.Scalar().empty())
      ctx.fail(pair.first, e.path, "keys must be non-empty strings");
    const std::string key = pair.first.Scalar();
    const std::string path = child_path(e.path, key);
    const auto [it, fresh] = seen.emplace(key, pair.first.Mark().line + 1);
    if (!fresh)
      ctx.fail(pair.first, path, fmt::format("duplicate key '{}' (first given on line {})", key,
                                             it->second));
    const SchemaNode* child = schema.kind == Kind::dict ? schema.element : schema.child(key);
    if (!child) unknown_key(ctx, pair.first, schema, key, path);
    check_node(ctx, Entry{pair.first, pair.second, path}, *child);
  }
}

[[noreturn]] void override_error(const std::string& path, const std::string& what,
                                 const char* flag = "--set") {
  throw InputError(flag, 0, 0, path, what);
}

std::optional<std::size_t> parse_index(std::string_view text) {
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace

const SchemaNode* SchemaNode::child(std::string_view key) const {
  for (const auto& [name, node] : keys)
    if (name == key) return node;
  return nullptr;
}

std::vector<std::string> SchemaNode::key_names() const {
  std::vector<std::string> names;
  for (const auto& entry : keys) names.push_back(entry.first);
  return names;
}

const SchemaNode& case_schema() {
  static const SchemaStore store;
  return store.root();
}

void check_tree(const CaseContext& ctx, const Entry& root) { check_node(ctx, root, case_schema()); }

namespace {

struct CheckedPath {
  std::vector<std::string> parts;
  std::vector<bool> is_index;  // per part: does it index a list?
};

// Splits a key path and checks it against the schema before anything touches the tree.
CheckedPath check_path(const std::string& path, const char* flag) {
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  const SchemaNode* schema = &case_schema();
  std::vector<bool> is_index;  // per part: does it index a list?
  std::string walked;
  for (const std::string& part : parts) {
    is_index.push_back(schema->kind == SchemaNode::Kind::list);
    if (part.empty()) override_error(path, "empty element in key path", flag);
    const std::string here = child_path(walked, part);
    switch (schema->kind) {
      case SchemaNode::Kind::leaf:
        override_error(path, fmt::format("'{}' takes a value and has no key '{}'", walked, part), flag);
      case SchemaNode::Kind::list:
        if (!parse_index(part))
          override_error(path, fmt::format("'{}' is a list: expected a numeric index, got '{}'",
                                           walked, part), flag);
        schema = schema->element;
        break;
      case SchemaNode::Kind::dict: schema = schema->element; break;
      case SchemaNode::Kind::map: {
        const SchemaNode* child = schema->child(part);
        if (!child) {
          const std::vector<std::string> names = schema->key_names();
          std::string hint = suggestion(part, names);
          if (hint.empty()) hint = fmt::format(" (allowed: {})", join(names, ", "));
          override_error(path, fmt::format("unknown {} '{}'{}", schema->noun, part, hint), flag);
        }
        schema = child;
        break;
      }
    }
    walked = here;
  }
  return {parts, is_index};
}

}  // namespace

void apply_unset(YAML::Node& root, const std::string& path) {
  const CheckedPath checked = check_path(path, "--unset");
  YAML::Node cur;
  cur.reset(root);
  for (std::size_t i = 0; i < checked.parts.size(); ++i) {
    const std::string& part = checked.parts[i];
    if (checked.is_index[i])
      override_error(path, "--unset removes a key of a map, not an element of a list", "--unset");
    if (!cur.IsMap() || !cur[part])
      override_error(path, fmt::format("cannot unset '{}': it is not in the case file", path),
                     "--unset");
    if (i + 1 == checked.parts.size()) {
      cur.remove(part);
      return;
    }
    YAML::Node next;
    next.reset(cur[part]);
    cur.reset(next);
  }
}

void apply_override(CaseContext& ctx, YAML::Node& root, const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    override_error(assignment, fmt::format("expected KEY=VALUE, got '{}'", assignment));
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  const CheckedPath checked = check_path(path, "--set");
  const std::vector<std::string>& parts = checked.parts;
  const std::vector<bool>& is_index = checked.is_index;
  std::string walked;

  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& ex) {
    override_error(path, fmt::format("invalid YAML value '{}': {}", text, ex.msg));
  }

  // Walk the tree; note that YAML::Node::operator= would rebind the node it is
  // called on (and so edit the tree), so moving down uses reset().
  YAML::Node cur;
  cur.reset(root);
  walked.clear();
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const bool last = i + 1 == parts.size();
    const std::string& part = parts[i];
    YAML::Node next;
    if (is_index[i]) {
      // An absent or empty (null) list starts empty, so index 0 appends.
      if (!cur.IsDefined() || cur.IsNull()) cur = YAML::Node(YAML::NodeType::Sequence);
      if (!cur.IsSequence())
        override_error(path, fmt::format("cannot set '{}': '{}' is not a list in the case file",
                                         path, walked));
      const std::size_t index = *parse_index(part);
      if (index > cur.size())
        override_error(path, fmt::format("index {} is out of range: '{}' has {} elements", index,
                                         walked, cur.size()));
      if (index == cur.size()) cur.push_back(YAML::Node(YAML::NodeType::Map));
      next.reset(cur[index]);
    } else {
      if (cur.IsScalar() || cur.IsSequence())
        override_error(path, fmt::format("cannot set '{}': '{}' is not a map in the case file",
                                         path, walked));
      next.reset(cur[part]);
    }
    if (last) {
      next = value;  // rebinds the tree's node to the parsed value
    } else {
      cur.reset(next);
      walked = child_path(walked, part);
    }
  }
  ctx.add_override_value(value);
  // time takes exactly one of steps and end_time: setting one replaces the other.
  if (path == "time.steps" || path == "time.end_time") {
    YAML::Node time;
    time.reset(root["time"]);
    const char* other = path == "time.steps" ? "end_time" : "steps";
    if (time.IsMap() && time[other]) time.remove(other);
  }
}

}  // namespace perifrac::case_detail
