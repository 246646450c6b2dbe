#pragma once
#include <cstddef>
#include <deque>
#include <vector>

namespace spinpdr::pdr {

/// Bounds the first and the last step of each walking bout. Both step models read the length
/// from the |a| range of the step, and starting from standing or stopping adds the
/// acceleration of getting the body going or of braking it to that range: on an independent
/// simulator's 150 m loop (issue 22) the last step came out at 1.33 m against 0.6 m typical. The
/// walking steps around an edge step have no such excess, so an edge step is capped at the median
/// length of its neighbours in the bout (raw lengths, the other edge step included when the bout is
/// short: the median of three ignores one outlier).
///
/// The constants below are physical, not fitted: in particular they were NOT fitted on the
/// shared IPIN trials (or on any recording).
struct EdgeStepParams {
  /// Steps further apart than this belong to different bouts: a person stood in between. A
  /// walking stride (two steps) takes 0.8-1.4 s, so even a slow walker's steps come within
  /// about 0.7 s of each other; 2 s is well over twice the slowest step and still shorter
  /// than any deliberate stop (turning round, waiting at a door).
  double bout_gap_s = 2.0;
  /// How many of an edge step's neighbours give the cap: three is the smallest count whose
  /// median ignores one outlier (the other edge of a short bout), and few enough to exist in
  /// most bouts and to keep the streaming delay to three steps.
  std::size_t neighbours = 3;
};

/// The median of the raw lengths `neighbours_m` (non-empty), the most an edge step may be.
double edge_cap_m(std::vector<double> neighbours_m);

/// The lengths of a whole recording's steps (times increasing) with each bout's first and last
/// step capped at edge_cap_m of its up to p.neighbours nearest steps in the bout; all other
/// steps, and bouts of one step, keep their lengths. The batch reference of EdgeStepBounder.
std::vector<double> bound_edge_steps_m(const std::vector<double>& t_s,
                                       const std::vector<double>& length_m,
                                       const EdgeStepParams& p = {});

/// bound_edge_steps_m as the steps come, with bounded delay. A step's length is final when
///  - it is a bout's first step: once p.neighbours more steps of its bout have come;
///  - any other step: once the next step of its bout has come (so it is not the last);
///  - and in either case once p.bout_gap_s has passed without a step (the bout ended, and
///    the bout's last step is capped);
/// and final lengths are handed out in step order (a step waits for the ones before it).
/// So a length is final at most p.neighbours steps, or p.bout_gap_s, after its step.
class EdgeStepBounder {
 public:
  struct Final {
    std::size_t index = 0;  ///< the step's number, counted from 0 in the order added
    double length_m = 0.0;  ///< bounded
  };

  explicit EdgeStepBounder(const EdgeStepParams& p = {}) : p_(p) {}
  /// A step at t_s (times increasing) of raw length length_m; returns the steps whose lengths
  /// became final, in order (possibly none).
  std::vector<Final> add(double t_s, double length_m);
  /// Time has reached t_s without a step: once the bout gap has passed, the bout's steps.
  std::vector<Final> advance(double t_s);
  /// The end of the recording: every step not yet final (the bout ends here).
  std::vector<Final> flush();
  std::size_t pending() const { return state_.pending.size(); }
  void reset() { state_ = State{}; }

 private:
  struct Step {
    std::size_t index = 0;
    double raw_m = 0.0;
  };
  void close_bout(std::vector<Final>& out);
  void emit_ready(std::vector<Final>& out);
  double first_cap_m() const;

  struct State {
    std::deque<Step> pending;     ///< of the open bout, oldest first
    std::deque<double> recent_m;  ///< the bout's last neighbours + 1 raw lengths
    std::size_t bout_steps = 0;   ///< steps of the open bout so far
    bool first_pending = false;   ///< the bout's first step is still in `pending`
    std::size_t next_index = 0;
    double last_t_s = 0.0;
  };
  EdgeStepParams p_;
  State state_;
};

}  // namespace spinpdr::pdr
