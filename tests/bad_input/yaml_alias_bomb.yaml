# expect: 9 regions
dimension: 2
discretization: {spacing: 0.01}
materials:
  rock: {density: 2500, youngs_modulus: 1e10, poisson_ratio: 0.2}
bodies:
  - {material: rock, region: {box: {min: [0, 0], max: [0.1, 0.1]}}}
time: {steps: 10}
regions:
  r0: &r0 {box: {min: [0, 0], max: [1, 1]}}
  r1: &r1 {union: [*r0, *r0, *r0, *r0, *r0, *r0, *r0, *r0, *r0, *r0]}
  r2: &r2 {union: [*r1, *r1, *r1, *r1, *r1, *r1, *r1, *r1, *r1, *r1]}
  r3: &r3 {union: [*r2, *r2, *r2, *r2, *r2, *r2, *r2, *r2, *r2, *r2]}
  r4: &r4 {union: [*r3, *r3, *r3, *r3, *r3, *r3, *r3, *r3, *r3, *r3]}
  r5: &r5 {union: [*r4, *r4, *r4, *r4, *r4, *r4, *r4, *r4, *r4, *r4]}
  r6: &r6 {union: [*r5, *r5, *r5, *r5, *r5, *r5, *r5, *r5, *r5, *r5]}
  r7: &r7 {union: [*r6, *r6, *r6, *r6, *r6, *r6, *r6, *r6, *r6, *r6]}
