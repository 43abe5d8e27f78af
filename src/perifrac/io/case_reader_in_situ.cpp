#include "perifrac/io/case_reader_in_situ.hpp"

#include <fmt/format.h>

#include "perifrac/io/parameter_fields.hpp"

namespace perifrac::case_detail {

void read_in_situ(const CaseContext& ctx, const MapView& root, CaseSpec& spec) {
  const auto section = root.get("in_situ");
  if (!section || is_null(*section)) return;
  const MapView m(ctx, *section);
  InSituSpec& s = spec.in_situ;
  s.source = ctx.ref(section->key, section->path);
  const Section<InSituSpec>& params = in_situ_params();
  read_field(ctx, m, params, "steps", s);
  read_field(ctx, m, params, "damping", s);
  read_field(ctx, m, params, "fracture_reference", s);
  read_field(ctx, m, params, "fluid", s);
  if (spec.time.solver == SolverKind::static_relaxation)
    ctx.fail(section->key, section->path,
             "in_situ applies to the dynamic solver (a static solve has no phases: it solves "
             "for the full load)");
}

std::string in_situ_yaml(const CaseSpec& spec) {
  const InSituSpec& s = spec.in_situ;
  if (!s.enabled()) return "# in_situ: (not set: bonds may break from the first step)\n";
  std::string out = "in_situ:\n";
  out += "  " + field_line(in_situ_params(), "steps", s) + "\n";
  if (s.damping)
    out += "  " + field_line(in_situ_params(), "damping", s) + "\n";
  else
    out += "  # damping: (not set: the case's damping)\n";
  out += "  " + field_line(in_situ_params(), "fracture_reference", s) + "\n";
  out += "  " + field_line(in_situ_params(), "fluid", s) + "\n";
  return out;
}

}  // namespace perifrac::case_detail
