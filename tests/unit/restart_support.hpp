#pragma once
// The restart tests' cases (test_restart.cpp, test_restart_threads.cpp, test_write_faults.cpp):
// a solid dynamic run with fracture (2D and 3D), a static (ADR) run, a coupled fluid run with
// inflow and a contact run, each with the step of its checkpoint, and the helpers that run
// them through the real command.
#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace perifrac::restart_test {

using namespace cli;  // the helpers of cli_support.hpp
namespace fs = std::filesystem;

struct RestartCase {
  std::string name;
  std::string yaml;
  long k;  // steps (iterations) before the restart
  int exit_code;  // of a run that reaches its end (static: never converges, 4)
  std::string end_key = "time.steps";
};
// The case's name in the test's name, not its bytes.
inline void PrintTo(const RestartCase& c, std::ostream* out) { *out << c.name; }

// A bar pulled apart from both ends, notched at its middle, mirrored at y = 0, pressed by a
// ramped body force: bonds break before and after the checkpoint (step 150).
inline constexpr const char* kSolid = R"(dimension: 2
discretization: {spacing: 0.001}
materials:
  m: {density: 1000, youngs_modulus: 1e9, poisson_ratio: 0.25, critical_stretch: 0.001}
bodies:
  - {name: bar, material: m, region: {box: {min: [0, 0], max: [0.03, 0.008]}}}
precracks:
  - segment: [[0.015, -0.002], [0.015, 0.003]]
symmetry_planes:
  - {axis: y, position: 0}
boundary_conditions:
  - {name: left, region: {box: {min: [0, 0], max: [0.002, 0.008]}}, velocity: {x: -1}}
  - {name: right, region: {box: {min: [0.028, 0], max: [0.03, 0.008]}}, velocity: {x: 1}}
  - {name: press, region: {box: {min: [0.01, 0.006], max: [0.02, 0.008]}}, body_force: [0, -1e9],
     ramp_steps: 200}
damping: 100
time: {steps: 20}
output: {frame_every: 50, series_every: 10}
)";

// The same in 3D (the tensors and vectors of three components), a rectangle precrack and a
// mirror plane at z = 0; the checkpoint at step 40.
inline constexpr const char* kSolid3d = R"(dimension: 3
discretization: {spacing: 0.001}
materials:
  m: {density: 1000, youngs_modulus: 1e9, poisson_ratio: 0.25, critical_stretch: 0.001}
bodies:
  - {name: bar, material: m, region: {box: {min: [0, 0, 0], max: [0.012, 0.004, 0.004]}}}
precracks:
  - rectangle: {corner: [0.006, -0.001, -0.001], edge1: [0, 0.003, 0], edge2: [0, 0, 0.006]}
symmetry_planes:
  - {axis: z, position: 0}
boundary_conditions:
  - {name: left, region: {box: {min: [0, 0, 0], max: [0.002, 0.004, 0.004]}}, velocity: {x: -1}}
  - {name: right, region: {box: {min: [0.01, 0, 0], max: [0.012, 0.004, 0.004]}}, velocity: {x: 1}}
time: {steps: 20}
output: {frame_every: 40, series_every: 5}
)";

// A face pressure on a plate with two symmetry planes and an aperture; the tolerance is out
// of reach, so the iterations run to max_iterations (exit 4).
inline constexpr const char* kStatic = R"(dimension: 2
discretization: {spacing: 0.1}
materials:
  rock: {density: 2500, youngs_modulus: 10e9, poisson_ratio: 0.2}
bodies:
  - {name: plate, material: rock, region: {box: {min: [0, 0], max: [1, 0.5]}}}
symmetry_planes:
  - {axis: x, position: 0}
  - {axis: y, position: 0}
boundary_conditions:
  - name: top
    pressure: {value: 1e6, face: [[0, 0.5], [1, 0.5]], normal: [0, -1]}
apertures:
  - {name: top, face: [[0, 0.5], [1, 0.5]], normal: [0, -1], samples: 4}
time: {solver: static, tolerance: 1e-300, max_iterations: 100}
output: {frame_every: 50, series_every: 5}
)";

// The KGD example (examples/kgd_injection.yaml) injecting 100 times faster (c0 300 m/s to
// keep the pressure within bounds), so that the inlet creates a new row of fluid points
// every 100 steps, before and after the checkpoint (step 150); the crack opens.
inline constexpr const char* kFluid = R"(dimension: 2
discretization: {spacing: 0.002, horizon: 3}
materials:
  pmma: {model: lps, density: 1180, youngs_modulus: 2.8e9, poisson_ratio: 0.37,
         fracture_toughness: 1.88e6}
bodies:
  - name: specimen
    material: pmma
    region:
      difference:
        base: {box: {min: [0, 0], max: [0.1, 0.075]}}
        minus: [{box: {min: [0.048, 0.065], max: [0.052, 0.085]}}]
  - {name: tube_left, material: pmma, rigid: true, region: {box: {min: [0.042, 0.075], max: [0.048, 0.099]}}}
  - {name: tube_right, material: pmma, rigid: true, region: {box: {min: [0.052, 0.075], max: [0.058, 0.099]}}}
precracks:
  - segment: [[0.05, 0.064], [0.05, 0.125]]
boundary_conditions:
  - {name: top, body: specimen, region: {box: {min: [0, 0.073], max: [0.1, 0.075]}}, fixed: [y]}
  - {name: confine_left, body: specimen, region: {box: {min: [0, 0], max: [0.006, 0.075]}},
     body_force: [1.6666666666666666e8, 0], ramp_steps: 1000}
  - {name: confine_right, body: specimen, region: {box: {min: [0.094, 0], max: [0.1, 0.075]}},
     body_force: [-1.6666666666666666e8, 0], ramp_steps: 1000}
fluids:
  - name: water
    region: {box: {min: [0.048, 0.065], max: [0.052, 0.099]}}
    rho0: 1000
    sound_speed: 300
    C_PST: 0.01
    v_max: 20
    C_l: 0.03333333333333333
    surface_density_floor: true
    density_diffusion: 0.1
    density_reinit_every: 30
    inflow: {region: {box: {min: [0.048, 0.091], max: [0.052, 0.105]}}, velocity: [0, -20]}
coupling: {wall_model: adami, slip: free_slip}
time: {dt: 1e-6, steps: 20}
output: {frame_every: 50, series_every: 10}
probes:
  - {name: injection, field: pressure, point: [0.05, 0.075]}
  - {name: fluid, field: fluid_front, axis: -y, min_neighbours: 2}
)";

// The contact example (examples/contact_blocks.yaml), smaller: the striker, pressed by a
// body force, lands on the base held at its bottom and stays in contact across the
// checkpoint (step 60, and the SIGTERM's, after step 30); a small skin rebuilds the contact
// list every ten-odd steps.
inline constexpr const char* kContact = R"(dimension: 2
discretization: {spacing: 0.001}
materials:
  polymer: {density: 1000, youngs_modulus: 1e9, poisson_ratio: 0.25}
bodies:
  - {name: base, material: polymer, region: {box: {min: [0, 0], max: [0.03, 0.008]}}}
  - {name: striker, material: polymer, region: {box: {min: [0.01, 0.0085], max: [0.02, 0.0145]}},
     initial_velocity: [0, -10]}
boundary_conditions:
  - {name: hold, body: base, region: {box: {min: [0, 0], max: [0.03, 0.001]}}, fixed: [x, y]}
  - {name: push, body: striker, region: {box: {min: [0.01, 0.0085], max: [0.02, 0.0145]}},
     body_force: [0, -1e9], ramp_steps: 50}
contact: {skin: 0.1}
time: {steps: 20}
output: {frame_every: 30, series_every: 5}
)";

// The solid case with bonds that soften (fracture_law: bilinear): their peak stretch is state.
inline std::string solid_bilinear() {
  std::string yaml = kSolid;
  const std::string from = "critical_stretch: 0.001}";
  yaml.replace(yaml.find(from), from.size(), "critical_stretch: 0.001, fracture_law: bilinear, softening_ratio: 4}");
  return yaml;
}

// kStatic loaded by water held at 1 MPa above the plate (reaching 2 delta across x = 0)
// instead of the face pressure: a fluid that is all held keeps the pairs of its first
// build (neighbors/fluid_neighbors.hpp, fix_pairs), which a restart must keep too.
inline std::string static_held_fluid() {
  std::string yaml = kStatic;
  const std::size_t from = yaml.find("boundary_conditions:"), to = yaml.find("apertures:");
  yaml.replace(from, to - from,
               "fluids:\n  - {name: water, region: {box: {min: [-0.6, 0.5], max: [1.0, 1.1]}}, "
               "rho0: 998, sound_speed: 1500, tait_exponent: 7, hold_pressure: 1e6}\n");
  return yaml;
}

// The solid case with an in-situ phase of `steps` steps: the bonds' in-situ stretches are
// state once the phase has ended (a checkpoint after it carries them, one before it not).
inline std::string solid_in_situ(long steps) {
  return std::string(kSolid) + "in_situ: {steps: " + std::to_string(steps) + ", damping: 100}\n";
}

inline std::vector<RestartCase> restart_cases() {
  return {{"solid_dynamic", kSolid, 150, 0},
          {"solid_bilinear", solid_bilinear(), 150, 0},
          {"in_situ_ends_before_the_checkpoint", solid_in_situ(100), 150, 0},
          {"in_situ_ends_after_the_checkpoint", solid_in_situ(200), 150, 0},
          {"solid_dynamic_3d", kSolid3d, 40, 0},
          {"static_adr", kStatic, 100, 4, "time.max_iterations"},
          {"static_held_fluid", static_held_fluid(), 100, 4, "time.max_iterations"},
          {"fluid_inflow", kFluid, 150, 0},
          {"contact", kContact, 60, 0}};
}

inline std::string set_end(const RestartCase& c, long steps) {
  return c.end_key + "=" + std::to_string(steps);
}

// `perifrac run` (or `run --restart`) with --set each of `sets`, on `threads` OpenMP threads;
// the exit code must be `code`.
inline Result run_with(const TempDir& dir, std::vector<std::string> args,
                       const std::vector<std::string>& sets, int code, int threads = 1) {
  for (const std::string& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  Result r = perifrac(args, dir, threads);
  EXPECT_EQ(r.code, code) << r.err;
  return r;
}

inline std::string hash_in(const fs::path& out) {
  return read_json(out / "summary.json").value("state_hash", std::string("none"));
}

}  // namespace perifrac::restart_test
