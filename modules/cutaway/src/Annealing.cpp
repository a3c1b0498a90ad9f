#include "flowlens/cutaway/Annealing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "flowlens/core/Error.h"

namespace flowlens::cutaway {
namespace {

// Each distinct configuration is evaluated once: annealing comes back to the same ones often,
// and an evaluation is a rendering.
class RememberedObjective {
 public:
  explicit RememberedObjective(const CutObjective& objective) : objective_(objective) {}
  double operator()(const CutConfiguration& c) {
    const auto key = keyOf(c);
    if (const auto found = values_.find(key); found != values_.end()) return found->second;
    // A value that is not a number ranks below every other, so that the search moves on.
    double value = objective_(c);
    if (!std::isfinite(value)) value = -std::numeric_limits<double>::infinity();
    values_.emplace(key, value);
    return value;
  }
  long evaluations() const { return static_cast<long>(values_.size()); }

 private:
  static std::vector<int> keyOf(const CutConfiguration& c) {
    std::vector<int> key;
    for (const auto& p : c) {
      key.push_back(static_cast<int>(p.shape));
      key.insert(key.end(), p.low.begin(), p.low.end());
      key.insert(key.end(), p.high.begin(), p.high.end());
    }
    return key;
  }
  const CutObjective& objective_;
  std::map<std::vector<int>, double> values_;
};

class Annealer {
 public:
  // One chain of `chains`: its own random stream from the seed, the values shared with the
  // others, and at most `maxMoves` moves.
  Annealer(const CutConfiguration& start, const CutGrid& grid, RememberedObjective& objective,
           const AnnealingParameters& p, int chain, long maxMoves)
      : grid_(grid),
        f_(objective),
        p_(p),
        random_(randomStream(p.seed, chain)),
        maxMoves_(maxMoves),
        current_(start) {
    value_ = f_(current_);
    best_ = {current_, value_, 0, 0};
  }

  // One Metropolis step at temperature t: true when a move that changes f was accepted.
  bool step(double t) {
    ++moves_;
    const auto candidates = neighbours(current_, grid_);
    if (candidates.empty()) return false;
    std::uniform_int_distribution<std::size_t> pick(0, candidates.size() - 1);
    const CutConfiguration& next = candidates[pick(random_)];
    const double value = f_(next);
    // Between two values that are not numbers the move is free (so that the search can leave
    // them), and no success.
    const double gain = value == value_ ? 0.0 : value - value_;
    lastWorsening_ = gain < 0.0 && std::isfinite(gain) ? -gain : 0.0;
    if (gain < 0.0 &&
        std::uniform_real_distribution<double>(0.0, 1.0)(random_) >= std::exp(gain / t))
      return false;
    current_ = next;
    value_ = value;
    if (value_ > best_.bestValue) {
      best_.best = current_;
      best_.bestValue = value_;
    }
    return gain != 0.0;
  }

  // Heating (3.2): a temperature that accepts most moves, from the mean worsening of S_H moves.
  double heat(const Progress& progress) {
    double worsening = 0.0;
    int worse = 0;
    for (int i = 0; i < p_.heatingSteps; ++i) {
      step(std::numeric_limits<double>::infinity());
      if (lastWorsening_ > 0.0) worsening += lastWorsening_, ++worse;
    }
    double t = worse > 0 ? -(worsening / worse) / std::log(p_.heatedAcceptance) : 1.0;
    while (!exhausted()) {
      progress.throwIfCancelled();
      int accepted = 0;
      for (int i = 0; i < p_.heatingSteps; ++i) {
        const CutConfiguration before = current_;
        step(t);
        if (!(current_ == before)) ++accepted;
      }
      if (accepted >= p_.heatedAcceptance * p_.heatingSteps) break;
      t *= p_.heatingFactor;
    }
    return t;
  }

  // `progress` from 0 to 1 over this chain.
  AnnealingResult run(const Progress& progress) {
    if (neighbours(current_, grid_).empty()) return best_;  // nowhere to move
    double t = heat(progress);
    for (int i = 0; i < p_.thermalisingSteps && !exhausted(); ++i) step(t);
    int frozen = 0;
    double done = 0.0;
    while (frozen < p_.frozenAfter && !exhausted()) {
      progress.throwIfCancelled();
      int successes = 0, steps = 0;
      for (; steps < p_.maxStepsPerTemperature && successes < p_.successesToCool; ++steps)
        if (step(t)) ++successes;
      frozen = successes < p_.successesToCool ? frozen + 1 : 0;
      t *= p_.cooling;
      ++best_.temperatures;
      // How many temperatures are left is not known: the share of moves that no longer succeed
      // grows towards freezing, and the frozen temperatures end it; never backwards.
      const double failing = 1.0 - double(successes) / std::max(steps, 1);
      done = std::max(done, 0.9 * failing + 0.1 * double(frozen) / p_.frozenAfter);
      progress.report("cutaway annealing", done);
    }
    // Our addition (the thesis stops once frozen): climbing from the best found until no
    // neighbour is better ends on the local optimum that annealing stopped near.
    while (p_.finalClimb && !exhausted()) {
      progress.throwIfCancelled();
      const auto climb = hillClimbStep(best_.best, best_.bestValue, grid_,
                                       [this](const CutConfiguration& c) { return f_(c); });
      if (!climb.moved) break;
      moves_ += static_cast<long>(neighbours(best_.best, grid_).size());
      best_.best = climb.configuration;
      best_.bestValue = climb.value;
    }
    return best_;
  }

  long moves() const { return moves_; }

 private:
  static std::mt19937_64 randomStream(std::uint64_t seed, int chain) {
    std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                           static_cast<std::uint32_t>(chain)};
    return std::mt19937_64(sequence);
  }
  bool exhausted() const { return moves_ >= maxMoves_; }

  const CutGrid& grid_;
  RememberedObjective& f_;
  const AnnealingParameters& p_;
  std::mt19937_64 random_;
  long maxMoves_;
  CutConfiguration current_;
  double value_ = 0.0;
  double lastWorsening_ = 0.0;
  AnnealingResult best_;
  long moves_ = 0;
};

}  // namespace

double volumePenalty(const CutConfiguration& configuration, const CutGrid& grid, double beta) {
  double mm3 = 0.0;
  for (const auto& p : configuration) mm3 += volumeMm3(p, grid);
  const double box = (grid.highLps - grid.lowLps).prod();
  if (!(box > 0.0)) throw InputError("the cutaway grid's box has no volume (a flat scene?)");
  return beta * 1000.0 * mm3 / box;
}

AnnealingResult anneal(const CutConfiguration& start, const CutGrid& grid,
                       const CutObjective& objective, const AnnealingParameters& parameters,
                       const Progress& progress) {
  if (parameters.chains < 1) throw InputError("annealing needs at least one chain");
  RememberedObjective f(objective);
  AnnealingResult best;
  long moves = 0;
  for (int chain = 0; chain < parameters.chains && moves < parameters.maxMoves; ++chain) {
    const Progress chainProgress =
        progress.part(double(chain) / parameters.chains, double(chain + 1) / parameters.chains);
    Annealer annealer(start, grid, f, parameters, chain, parameters.maxMoves - moves);
    const AnnealingResult found = annealer.run(chainProgress);
    moves += annealer.moves();
    if (chain == 0 || found.bestValue > best.bestValue) best = found;
  }
  best.evaluations = f.evaluations();
  return best;
}

ClimbStep hillClimbStep(const CutConfiguration& current, double currentValue, const CutGrid& grid,
                        const CutObjective& objective) {
  ClimbStep out{current, currentValue, false};
  for (const auto& next : neighbours(current, grid)) {
    const double value = objective(next);
    if (value > out.value) out = {next, value, true};
  }
  return out;
}

}  // namespace flowlens::cutaway
