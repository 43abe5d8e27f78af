#include "perifrac/io/case_reader_contact.hpp"

#include <fmt/format.h>

#include "perifrac/io/parameter_fields.hpp"

namespace perifrac::case_detail {

void read_contact(const CaseContext& ctx, const MapView& root, CaseSpec& spec) {
  const auto section = root.get("contact");
  if (!section || is_null(*section)) return;
  const MapView m(ctx, *section);
  ContactSpec& c = spec.contact;
  c.enabled = true;
  c.source = ctx.ref(section->key, section->path);
  const Section<ContactSpec>& params = contact_params();
  if (auto e = read_field(ctx, m, params, "distance", c)) {
    if (c.distance_factor < kMinContactDistance || c.distance_factor > spec.horizon_factor)
      ctx.fail(e->value, e->path,
               fmt::format("contact distance is a multiple of spacing and must lie in [{}, horizon "
                           "= {}], got {}",
                           kMinContactDistance, spec.horizon_factor, c.distance_factor));
  }
  read_field(ctx, m, params, "stiffness", c);
  read_field(ctx, m, params, "self_contact", c);
  if (auto e = read_field(ctx, m, params, "skin", c)) {
    if (c.skin_factor > spec.horizon_factor)
      ctx.fail(e->value, e->path,
               fmt::format("contact skin is a multiple of spacing and must be in (0, horizon = {}], "
                           "got {}",
                           spec.horizon_factor, c.skin_factor));
  }
}

std::string contact_yaml(const CaseSpec& spec) {
  const ContactSpec& c = spec.contact;
  if (!c.enabled) return "# contact: (not set: no contact forces)\n";
  std::string out = "contact:\n";
  for (const Field<ContactSpec>& field : contact_params().fields)
    out += "  " + field_line(contact_params(), field.key, c) + "\n";
  return out;
}

}  // namespace perifrac::case_detail
