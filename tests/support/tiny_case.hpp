#pragma once
// The smallest dem-run case the CLI tests run many times (checkpoint fuzzing,
// derived-quantity checks): 60 disks in 2D simple shear, 3 outputs, a second.
namespace gr::testing {

inline constexpr const char* kTinyShear2dCase = R"([system]
dimension = 2
geometry = simple_shear
n_particles = 60
Lx = 12

[contact]
kappa = 1e4
mu_p = 0.4

[load]
P_wall_over_P0 = 1
V_wall_over_V0 = 0.1

[prepare]
compaction_time = 1

[run]
delta_n = 20
n_out = 3
)";

}  // namespace gr::testing
