#pragma once
// Placing cutaways by simulated annealing (thesis 3.2) and following camera or time changes by
// hill climbing (3.3), on any objective: the optimiser knows nothing of rendering.

#include <cstdint>
#include <functional>

#include "flowlens/core/Progress.h"
#include "flowlens/cutaway/CutConfiguration.h"

namespace flowlens::cutaway {

// f of a configuration, higher is better: Eq. 1, the rendered degree-of-interest term less
// volumePenalty.
using CutObjective = std::function<double(const CutConfiguration&)>;

// Eq. 1's penalty: beta times V(P), the primitives' volume in thousandths of the grid's box (the
// cells of Table 2's n = 10 grid), so that it stays when the grid is refined.
double volumePenalty(const CutConfiguration& configuration, const CutGrid& grid, double beta);

// Table 2 of the thesis but for our additions, measured on bench/cutaway_search's scene (one
// cuboid, n = 10, 128^2; docs/cutaways.md): there one chain of Table 2 found the exhaustive
// optimum in 7 of 50 runs, four chains cooling at 0.99 from a heated acceptance of 0.5 in 198 of
// 200, at about 10 times the evaluations (16 % of the exhaustive search's). The thesis gives no
// heating factor and no cap on evaluations, and has neither chains nor the final climb.
struct AnnealingParameters {
  int heatingSteps = 100;            // S_H: moves per temperature while heating
  double heatedAcceptance = 0.5;     // heating stops once this share is accepted (thesis: 0.8)
  double heatingFactor = 2.0;        // the temperature's rise per heating round
  int thermalisingSteps = 100;       // S_T: moves at the heated temperature before cooling
  int successesToCool = 75;          // S_S: accepted moves that end a temperature
  int maxStepsPerTemperature = 750;  // S_max (about 10 S_S)
  double cooling = 0.99;             // m_T (Table 2: 0.9)
  int frozenAfter = 3;               // temperatures in a row short of S_S successes
  // Independent chains from the start, each with its own random stream, sharing the values:
  // the best of them is the result (our addition).
  int chains = 4;
  long maxMoves = 600000;  // moves tried at most, all chains: a bound on the work
  // Once frozen, climb from the best found until no neighbour is better (our addition).
  bool finalClimb = true;
  std::uint64_t seed = 1;  // the same seed gives the same placement
};

struct AnnealingResult {
  CutConfiguration best;
  double bestValue = 0.0;
  long evaluations = 0;  // distinct configurations evaluated (each once: values are kept)
  int temperatures = 0;  // cooling steps until frozen
};

// From `start`, every move a random neighbour (CutConfiguration.h), accepted with the Metropolis
// probability min(1, exp((f_new - f) / T)) for a maximisation (the thesis prints the inequality
// the other way round). Reports progress by temperature; throws CancelledError when asked.
AnnealingResult anneal(const CutConfiguration& start, const CutGrid& grid,
                       const CutObjective& objective, const AnnealingParameters& parameters,
                       const Progress& progress = {});

// One step of hill climbing: every neighbour of `current` evaluated (at most 12 per primitive),
// and the best taken when it beats `currentValue`; otherwise `current` stays.
struct ClimbStep {
  CutConfiguration configuration;
  double value = 0.0;
  bool moved = false;
};
ClimbStep hillClimbStep(const CutConfiguration& current, double currentValue, const CutGrid& grid,
                        const CutObjective& objective);

}  // namespace flowlens::cutaway
