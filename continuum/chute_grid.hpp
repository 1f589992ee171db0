#pragma once
// The chute cross-section grid (docs/continuum.md; Kim & Kamrin SM S3): velocity
// v_x on ny x nz nodes over y in [0, W], z in [0, H] (paper: 41 x 50), the
// stress and viscosity at the (ny-1) x (nz-1) cell centres (paper: 40 x 49).
// Nodes on y = 0, y = W and z = 0 are no-slip (v = 0); nodes on z = H carry
// the traction-free condition, so the unknowns are the interior nodes plus the
// free-surface row.
#include <cstddef>
#include <stdexcept>

namespace gr::continuum {

struct ChuteGrid {
  std::size_t ny = 41, nz = 50;
  double W = 20, H = 20;

  ChuteGrid() = default;
  ChuteGrid(std::size_t ny_, std::size_t nz_, double W_, double H_) : ny(ny_), nz(nz_), W(W_), H(H_) {
    if (ny < 3 || nz < 2) throw std::invalid_argument("chute grid needs at least 3 x 2 nodes");
    if (!(W > 0) || !(H > 0)) throw std::invalid_argument("chute grid needs W, H > 0");
  }
  double hy() const { return W / static_cast<double>(ny - 1); }
  double hz() const { return H / static_cast<double>(nz - 1); }
  double y(std::size_t j) const { return hy() * static_cast<double>(j); }
  double z(std::size_t k) const { return hz() * static_cast<double>(k); }
  std::size_t nodes() const { return ny * nz; }
  std::size_t node(std::size_t j, std::size_t k) const { return j * nz + k; }
  std::size_t cells_y() const { return ny - 1; }
  std::size_t cells_z() const { return nz - 1; }
  std::size_t cells() const { return cells_y() * cells_z(); }
  std::size_t cell(std::size_t j, std::size_t k) const { return j * cells_z() + k; }  // centre (y_j + hy/2, z_k + hz/2)
  // Unknowns: j = 1..ny-2, k = 1..nz-1.
  bool is_unknown(std::size_t j, std::size_t k) const { return j > 0 && j + 1 < ny && k > 0; }
  std::size_t unknowns() const { return (ny - 2) * (nz - 1); }
  std::size_t unknown(std::size_t j, std::size_t k) const { return (j - 1) * (nz - 1) + (k - 1); }
};

}  // namespace gr::continuum
