#include "dem/work_split.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gr::dem {

namespace {

std::vector<double> edges_of(const std::vector<double>& shares) {
  double total = 0;
  for (double w : shares) total += w;
  std::vector<double> edge(shares.size() + 1, 0.0);
  for (std::size_t t = 0; t < shares.size(); ++t) edge[t + 1] = edge[t] + shares[t] / total;
  edge.back() = 1.0;  // exactly: the last block ends at the last item
  return edge;
}

}  // namespace

void WorkSplit::prepare(std::size_t nt) {
  if (threads() == nt) return;
  fixed_ = false;
  edge_ = edges_of(std::vector<double>(nt, 1.0));
  busy_.assign(nt, Busy{});
}

ParticleBlock WorkSplit::block(std::size_t n, std::size_t t) const {
  auto at = [&](std::size_t u) {
    if (u == 0) return std::size_t{0};
    if (u >= threads()) return n;
    return std::min(n, static_cast<std::size_t>(std::llround(edge_[u] * static_cast<double>(n))));
  };
  return ParticleBlock{at(t), at(t + 1)};
}

void WorkSplit::rebalance() {
  const std::size_t nt = threads();
  if (fixed_ || nt <= 1) return;
  std::vector<double> speed(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const double share = edge_[t + 1] - edge_[t];
    if (!(busy_[t].seconds > 0.0)) return;  // keep the times until every thread has some
    speed[t] = share / busy_[t].seconds;
  }
  double total_speed = 0;
  for (double s : speed) total_speed += s;
  // Halfway to the shares that would have finished together; no thread
  // below a tenth of an even share, so that one slow interval cannot starve it.
  std::vector<double> share(nt);
  const double floor = 0.1 / static_cast<double>(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const double now = edge_[t + 1] - edge_[t];
    share[t] = std::max(floor, 0.5 * now + 0.5 * speed[t] / total_speed);
  }
  edge_ = edges_of(share);
  for (Busy& b : busy_) b.seconds = 0;
}

void WorkSplit::fix(const std::vector<double>& shares) {
  if (shares.empty()) throw std::invalid_argument("WorkSplit::fix: no shares");
  for (double w : shares)
    if (!(w > 0.0) || !std::isfinite(w)) throw std::invalid_argument("WorkSplit::fix: shares must be positive");
  edge_ = edges_of(shares);
  busy_.assign(shares.size(), Busy{});
  fixed_ = true;
}

}  // namespace gr::dem
