#pragma once
// Internal: the names of the parameters' enumerations, one table for both directions.

#include <string>
#include <utility>
#include <vector>

#include "flowlens/core/Error.h"
#include "flowlens/pipeline/CaseParameters.h"
#include "flowlens/preprocess/PhaseUnwrapping.h"

namespace flowlens::pipeline::detail {

template <typename E>
using Names = std::vector<std::pair<E, std::string>>;

// The unwrap methods' names are preprocess' own.
inline const Names<preprocess::UnwrapMethod> kUnwrapNames = [] {
  Names<preprocess::UnwrapMethod> names;
  for (const auto m : {preprocess::UnwrapMethod::Auto, preprocess::UnwrapMethod::Laplacian4D,
                       preprocess::UnwrapMethod::Temporal, preprocess::UnwrapMethod::None})
    names.emplace_back(m, preprocess::methodName(m));
  return names;
}();
inline const Names<segment::PcmraVariant> kPcmraNames = {
    {segment::PcmraVariant::MagnitudeWeighted, "eq5"},
    {segment::PcmraVariant::PseudoComplexDifference, "pseudo-complex-difference"}};
inline const Names<segment::ThresholdMethod> kThresholdNames = {
    {segment::ThresholdMethod::AboveNoise, "above-noise"},
    {segment::ThresholdMethod::Otsu, "otsu"},
    {segment::ThresholdMethod::FractionOfMax, "fraction-of-max"},
    {segment::ThresholdMethod::Percentile, "percentile"}};
// The filters' names are analysis' own.
inline const Names<analysis::FilterMethod> kFilterNames = [] {
  Names<analysis::FilterMethod> names;
  for (const auto m : {analysis::FilterMethod::None, analysis::FilterMethod::Pod,
                       analysis::FilterMethod::Gaussian, analysis::FilterMethod::DivergenceFree})
    names.emplace_back(m, analysis::filterMethodName(m));
  return names;
}();
inline const Names<analysis::PodModeRule> kModeRuleNames = {
    {analysis::PodModeRule::Noise, "noise"},
    {analysis::PodModeRule::Energy, "energy"},
    {analysis::PodModeRule::Count, "count"}};
inline const Names<analysis::DerivativeMethod> kDerivativeNames = {
    {analysis::DerivativeMethod::GaussianDerivative, "gaussian-derivative"},
    {analysis::DerivativeMethod::CentralDifference, "central-difference"}};
inline const Names<LastStage> kStageNames = {{LastStage::All, "all"},
                                             {LastStage::Correction, "correction"},
                                             {LastStage::Segmentation, "segmentation"}};

template <typename E>
std::string nameOf(const Names<E>& names, E value) {
  for (const auto& [e, n] : names)
    if (e == value) return n;
  return "?";
}

template <typename E>
std::vector<std::string> namesOf(const Names<E>& names) {
  std::vector<std::string> out;
  for (const auto& entry : names) out.push_back(entry.second);
  return out;
}

template <typename E>
E parseName(const Names<E>& names, const std::string& text, const std::string& what) {
  std::string known;
  for (const auto& [e, n] : names) {
    if (text == n) return e;
    known += (known.empty() ? "" : ", ") + n;
  }
  throw InputError("unknown " + what + " '" + text + "' (known: " + known + ")");
}

}  // namespace flowlens::pipeline::detail
