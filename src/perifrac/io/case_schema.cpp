#include "perifrac/io/case_schema.hpp"

#include <fmt/format.h>

#include <charconv>
#include <map>

#include "perifrac/core/error.hpp"

namespace perifrac::case_detail {

namespace {

using Keys = std::vector<std::pair<std::string, const SchemaNode*>>;

SchemaNode map_of(Keys keys) {
  SchemaNode node;
  node.kind = SchemaNode::Kind::map;
  node.keys = std::move(keys);
  return node;
}

SchemaNode collection(SchemaNode::Kind kind, const SchemaNode* element, std::string expected) {
  SchemaNode node;
  node.kind = kind;
  node.element = element;
  node.expected = std::move(expected);
  return node;
}

// Every schema node lives here, at a fixed address, so they can point at each
// other (a region contains regions).
struct SchemaStore {
  SchemaNode leaf;
  SchemaNode box, cylinder, annulus, tube, region_list, difference, region;
  SchemaNode material, materials, regions;
  SchemaNode discretization;
  SchemaNode body, bodies;
  SchemaNode rectangle, disk, precrack, precracks;
  SchemaNode components, face_pressure, boundary, boundaries;
  SchemaNode aperture, apertures;
  SchemaNode probe, probes;
  SchemaNode symmetry_plane, symmetry_planes;
  SchemaNode time, output;
  SchemaNode inflow, fluid, fluids, coupling;
  SchemaNode contact;
  SchemaNode root;

  SchemaStore() {
    const SchemaNode* v = &leaf;
    box = map_of({{"min", v}, {"max", v}});
    cylinder = map_of({{"center", v}, {"radius", v}, {"axis", v}, {"length_min", v},
                       {"length_max", v}});
    annulus = map_of({{"center", v}, {"inner_radius", v}, {"outer_radius", v}});
    tube = map_of({{"center", v}, {"inner_radius", v}, {"outer_radius", v}, {"axis", v},
                   {"length_min", v}, {"length_max", v}});
    region_list = collection(SchemaNode::Kind::list, &region, "a list of regions");
    difference = map_of({{"base", &region}, {"minus", &region_list}});
    region = map_of({{"box", &box}, {"cylinder", &cylinder}, {"annulus", &annulus},
                     {"tube", &tube}, {"polygon", v}, {"union", &region_list},
                     {"difference", &difference}, {"everywhere", v}});
    region.noun = "region type";
    region.expected = "a region (a map such as {box: {...}}, or the name of an entry of regions)";
    region.allow_scalar = true;

    material = map_of({{"model", v}, {"density", v}, {"youngs_modulus", v}, {"poisson_ratio", v},
                       {"bulk_modulus", v}, {"shear_modulus", v}, {"influence", v},
                       {"influence_alpha", v}, {"fracture_energy", v},
                       {"fracture_toughness", v}, {"critical_stretch", v},
                       {"fracture_calibration", v}, {"stabilization", v}});
    materials = collection(SchemaNode::Kind::dict, &material, "a map of material name to material");
    regions = collection(SchemaNode::Kind::dict, &region, "a map of region name to region");
    discretization = map_of({{"spacing", v}, {"horizon", v}, {"lattice_angle", v},
                             {"lattice_origin", v}, {"partial_volumes", v}});

    body = map_of({{"name", v}, {"material", v}, {"region", &region}, {"rigid", v},
                   {"initial_velocity", v}, {"initial_displacement_gradient", v},
                   {"initial_displacement_origin", v}});
    bodies = collection(SchemaNode::Kind::list, &body, "a list of bodies");

    rectangle = map_of({{"corner", v}, {"edge1", v}, {"edge2", v}});
    disk = map_of({{"center", v}, {"normal", v}, {"radius", v}});
    precrack = map_of({{"segment", v}, {"rectangle", &rectangle}, {"disk", &disk}});
    precrack.noun = "precrack type";
    precracks = collection(SchemaNode::Kind::list, &precrack, "a list of precracks");

    components = map_of({{"x", v}, {"y", v}, {"z", v}});
    components.noun = "component";
    components.expected = "a map of component to value, such as {y: 0.01}";
    face_pressure = map_of({{"value", v}, {"face", v}, {"normal", v}});
    boundary = map_of({{"name", v}, {"region", &region}, {"body", v}, {"fixed", v},
                       {"velocity", &components}, {"body_force", v}, {"pressure", &face_pressure},
                       {"ramp_steps", v}, {"no_fail", v}});
    boundaries = collection(SchemaNode::Kind::list, &boundary, "a list of boundary conditions");

    symmetry_plane = map_of({{"axis", v}, {"position", v}, {"region", &region}});
    symmetry_planes = collection(SchemaNode::Kind::list, &symmetry_plane, "a list of symmetry planes");

    probe = map_of({{"name", v}, {"point", v}, {"field", v}, {"axis", v}, {"min_neighbours", v},
                    {"direction", v}, {"threshold", v}});
    probes = collection(SchemaNode::Kind::list, &probe, "a list of probes");
    aperture = map_of({{"name", v}, {"face", v}, {"normal", v}, {"symmetric", v}, {"samples", v}});
    apertures = collection(SchemaNode::Kind::list, &aperture, "a list of aperture outputs");

    inflow = map_of({{"region", &region}, {"velocity", v}});
    fluid = map_of({{"name", v}, {"region", &region}, {"rho0", v}, {"sound_speed", v},
                    {"tait_exponent", v}, {"background_pressure", v}, {"viscosity", v},
                    {"hydrostatic_initial", v}, {"C_PST", v}, {"v_max", v}, {"C_l", v},
                    {"C_q", v}, {"C_RF", v}, {"density_reinit_every", v},
                    {"surface_density_floor", v}, {"density_diffusion", v},
                    {"hold_pressure", v}, {"inflow", &inflow}});
    fluids = collection(SchemaNode::Kind::list, &fluid, "a list of fluids");
    coupling = map_of({{"wall_model", v}, {"slip", v}, {"mirror_walls", v}});
    contact = map_of({{"distance", v}, {"stiffness", v}, {"self_contact", v}, {"skin", v}});

    time = map_of({{"solver", v}, {"steps", v}, {"end_time", v}, {"dt", v}, {"safety_factor", v},
                   {"tolerance", v}, {"max_iterations", v}});
    output = map_of({{"frame_every", v}, {"series_every", v}, {"fields", v}});

    root = map_of({{"dimension", v}, {"thickness", v}, {"discretization", &discretization},
                   {"materials", &materials}, {"regions", &regions}, {"bodies", &bodies},
                   {"precracks", &precracks}, {"boundary_conditions", &boundaries},
                   {"symmetry_planes", &symmetry_planes},
                   {"gravity", v}, {"damping", v}, {"probes", &probes}, {"apertures", &apertures},
                   {"fluids", &fluids},
                   {"coupling", &coupling}, {"contact", &contact}, {"time", &time},
                   {"output", &output}});
    root.expected = "a map of top-level keys (dimension, discretization, materials, ...)";
  }
  SchemaStore(const SchemaStore&) = delete;
  SchemaStore& operator=(const SchemaStore&) = delete;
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
  return store.root;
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
