#pragma once
// The DEM's coarse-grained inclined-chute fields (/fields/lines of a dem-run
// run file or of a cg output, with the run's /case) brought onto the
// continuum cross-section.
//
// Geometry of the DEM cell (dem/simulation.cpp): y is periodic over Ly, the
// middle half y in [Ly/4, 3Ly/4) is driven +x and the outer quarters -x, so
// the mean velocity vanishes on the planes y = Ly/4 and 3Ly/4 by symmetry.
// The continuum section y_c in [0, W = Ly/2] between two such planes has four
// DEM images: y = Ly/4 + y_c and 3Ly/4 - y_c (flowing +x), and 3Ly/4 + y_c and
// Ly/4 - y_c (flowing -x, velocity sign flipped). Fields are averaged over the
// images (four times the statistics) and bilinearly interpolated in (y, z);
// heights are measured from the DEM floor (z_c = z - floor).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/case_info.hpp"
#include "continuum/chute_grid.hpp"

namespace gr::continuum {

struct DemLineFields {
  std::string path, group;
  CaseInfo run_case;                          // the DEM run's /case (tan_theta, Ly, ...)
  std::size_t ny = 0, nz = 0;
  double Ly = 0, floor = 0;
  std::vector<double> y, z;                   // line positions (DEM frame)
  std::vector<double> theta, vx, vx_error;    // indexed j * nz + k
  std::vector<double> phi;                    // packing fraction on the lines, j * nz + k
  std::vector<std::uint8_t> usable;           // not dilute, P > 0
};

// Reads a run file or cg output; IoError when the file or the line fields are
// missing, InputError when /case is.
DemLineFields read_dem_line_fields(const std::string& path);

// A field at the continuum point (y_c, z_c): the mean over the images that
// have usable lines around them; nullopt where none has. odd: flip the sign
// on the -x images (velocity).
std::optional<double> section_value(const DemLineFields& dem, const std::vector<double>& field, double y_c, double z_c,
                                    bool odd);

// Theta at the continuum cell centres. Cells without usable DEM data (above
// the DEM surface, or in a dilute line) take the nearest usable value in their
// column; throws std::invalid_argument if a whole column has none.
std::vector<double> theta_at_cells(const DemLineFields& dem, const ChuteGrid& grid);

struct SectionComparison {
  std::vector<double> v_dem;         // at the continuum nodes (NaN where no DEM data)
  std::vector<double> v_dem_error;   // jackknife error of the image mean
  double relative_l2 = 0;            // over nodes with DEM data
  std::size_t nodes_compared = 0;
};

SectionComparison compare_with_dem(const DemLineFields& dem, const ChuteGrid& grid, const std::vector<double>& v_nodes);

// The DEM layer's mass-equivalent depth: the height of a layer at the
// continuum's packing fraction phi with the DEM's mass per unit floor area,
//     H = (1 / phi) int phi_DEM(z) dz,
// phi_DEM the mean over all lines in y at each height (dilute lines
// included: mass is mass), integrated from the floor by the midpoint rule on
// the lines z_k = floor + (k + 1/2) dz. With it the continuum's lithostatic
// floor pressure equals the DEM layer's weight. InputError (naming `flag`)
// when the line grid stops inside the layer (its top row not dilute) or
// holds no finite phi.
double mass_equivalent_depth(const DemLineFields& dem, double phi, const std::string& flag);

}  // namespace gr::continuum
