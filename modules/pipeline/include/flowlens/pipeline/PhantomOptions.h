#pragma once
// The options of `flowlens-cli phantom`, described once (core/OptionSpec.h) with the recipe's
// defaults (PhantomCase.h) and the ranges a simulation can be asked for.

#include <vector>

#include "flowlens/core/OptionSpec.h"
#include "flowlens/pipeline/PhantomCase.h"

namespace flowlens::pipeline {

std::vector<OptionSpec> phantomOptions();

// The recipe the options give. Throws InputError for a combination the options alone cannot
// refuse (a variant of another style, more fold-over rows than half the grid's rows).
PhantomRecipe phantomRecipeFromOptions(const OptionValues& values);

}  // namespace flowlens::pipeline
