#include "spinpdr/pdr/edge_steps.h"

#include <algorithm>
#include <stdexcept>

#include "spinpdr/stats/order.h"

namespace spinpdr::pdr {

double edge_cap_m(std::vector<double> neighbours_m) {
  const auto m = stats::median(std::move(neighbours_m));
  if (!m) throw std::invalid_argument("edge_cap_m: no neighbours");
  return *m;
}

std::vector<double> bound_edge_steps_m(const std::vector<double>& t_s,
                                       const std::vector<double>& length_m,
                                       const EdgeStepParams& p) {
  if (t_s.size() != length_m.size())
    throw std::invalid_argument("bound_edge_steps_m: times and lengths differ in number");
  std::vector<double> out = length_m;
  const std::size_t n = t_s.size(), k = p.neighbours;
  for (std::size_t begin = 0; begin < n;) {
    std::size_t end = begin + 1;  // one past the bout's last step
    while (end < n && t_s[end] - t_s[end - 1] < p.bout_gap_s) ++end;
    if (end - begin >= 2 && k > 0) {
      const auto first = length_m.begin() + static_cast<std::ptrdiff_t>(begin);
      const auto last = length_m.begin() + static_cast<std::ptrdiff_t>(end - 1);
      const std::size_t m = std::min(k, end - begin - 1);
      const auto d = static_cast<std::ptrdiff_t>(m);
      out[begin] = std::min(*first, edge_cap_m({first + 1, first + 1 + d}));
      out[end - 1] = std::min(*last, edge_cap_m({last - d, last}));
    }
    begin = end;
  }
  return out;
}

double EdgeStepBounder::first_cap_m() const {
  const auto& q = state_.pending;
  const std::size_t m = std::min(p_.neighbours, q.size() - 1);
  std::vector<double> v;
  for (std::size_t i = 1; i <= m; ++i) v.push_back(q[i].raw_m);
  return edge_cap_m(std::move(v));
}

void EdgeStepBounder::emit_ready(std::vector<Final>& out) {
  auto& s = state_;
  if (s.first_pending) {
    if (s.bout_steps <= p_.neighbours) return;  // its neighbours are not all in yet
    out.push_back({s.pending.front().index, std::min(s.pending.front().raw_m, first_cap_m())});
    s.pending.pop_front();
    s.first_pending = false;
  }
  // A later step has come, so these are not the bout's last.
  while (s.pending.size() > 1) {
    out.push_back({s.pending.front().index, s.pending.front().raw_m});
    s.pending.pop_front();
  }
}

void EdgeStepBounder::close_bout(std::vector<Final>& out) {
  auto& s = state_;
  if (s.pending.empty()) return;
  const bool has_neighbours = s.bout_steps >= 2 && p_.neighbours > 0;
  if (s.first_pending && s.pending.size() > 1) {
    out.push_back({s.pending.front().index, has_neighbours
                                                ? std::min(s.pending.front().raw_m, first_cap_m())
                                                : s.pending.front().raw_m});
    s.pending.pop_front();
  }
  while (s.pending.size() > 1) {
    out.push_back({s.pending.front().index, s.pending.front().raw_m});
    s.pending.pop_front();
  }
  const Step last = s.pending.front();
  double length = last.raw_m;
  if (has_neighbours) {
    // recent_m ends with the last step itself; the ones before it are its neighbours.
    length = std::min(length, edge_cap_m({s.recent_m.begin(), s.recent_m.end() - 1}));
  }
  out.push_back({last.index, length});
  const std::size_t next = s.next_index;
  s = State{};
  s.next_index = next;
}

std::vector<EdgeStepBounder::Final> EdgeStepBounder::add(double t_s, double length_m) {
  std::vector<Final> out;
  auto& s = state_;
  if (s.bout_steps > 0 && t_s - s.last_t_s >= p_.bout_gap_s) close_bout(out);
  s.pending.push_back({s.next_index++, length_m});
  s.recent_m.push_back(length_m);
  while (s.recent_m.size() > p_.neighbours + 1) s.recent_m.pop_front();
  if (s.bout_steps == 0) s.first_pending = true;
  ++s.bout_steps;
  s.last_t_s = t_s;
  emit_ready(out);
  return out;
}

std::vector<EdgeStepBounder::Final> EdgeStepBounder::advance(double t_s) {
  std::vector<Final> out;
  if (state_.bout_steps > 0 && t_s - state_.last_t_s >= p_.bout_gap_s) close_bout(out);
  return out;
}

std::vector<EdgeStepBounder::Final> EdgeStepBounder::flush() {
  std::vector<Final> out;
  close_bout(out);
  return out;
}

}  // namespace spinpdr::pdr
