// flowlens-cli's command table and parser (app/cli/CommandLine.h), in-process: every default is
// a valid value of its option and equals the default of the struct it fills, and the parser
// takes what a user types.

#include <gtest/gtest.h>

#include <set>

#include "CommandLine.h"
#include "flowlens/core/Error.h"
#include "flowlens/dicom/ImportCommandOptions.h"
#include "flowlens/pipeline/PhantomOptions.h"
#include "flowlens/render/RenderOptions.h"
#include "flowlens/review/CaseRenderOptions.h"

using namespace flowlens;
using cli::UsageError;

namespace {

cli::CommandLine parse(const std::string& command, const std::vector<std::string>& args) {
  return cli::parseCommandLine(cli::commandSpec(command), args);
}

// The UsageError's message, "" when the line parses.
std::string refusal(const std::string& command, const std::vector<std::string>& args) {
  try {
    parse(command, args);
    return "";
  } catch (const UsageError& e) {
    return e.what();
  }
}

// The options of a command with none given: every value is its default.
OptionValues defaults(const std::string& command) {
  return OptionValues(cli::acceptedOptions(cli::commandSpec(command)));
}

}  // namespace

TEST(CommandLine, EveryOptionHasOneNameAndAValidDefault) {
  for (const auto& command : cli::commands()) {
    std::set<std::string> names;
    for (const auto& o : cli::acceptedOptions(command)) {
      EXPECT_TRUE(names.insert(o.name).second) << command.name << " has --" << o.name << " twice";
      EXPECT_FALSE(o.meaning.empty()) << command.name << " --" << o.name << " says nothing";
      if (o.defaultValue.empty()) continue;
      EXPECT_NO_THROW(checkOptionValue(o, o.defaultValue))
          << command.name << " --" << o.name << " defaults to '" << o.defaultValue
          << "', which it refuses";
    }
    for (const auto& r : command.required) EXPECT_TRUE(names.count(r)) << command.name << " " << r;
  }
}

TEST(CommandLine, RenderDefaultsAreTheParameterStructsDefaults) {
  const OptionValues values = defaults("render");
  const render::StyleParameters p = render::styleParametersFromOptions(values);
  const render::StyleParameters d;
  EXPECT_EQ(p.transparency.s, d.transparency.s);
  EXPECT_EQ(p.transparency.iterations, d.transparency.iterations);
  EXPECT_EQ(p.transparency.lambdaAlpha, d.transparency.lambdaAlpha);
  EXPECT_EQ(p.transparency.lambdaBeta, d.transparency.lambdaBeta);
  EXPECT_EQ(p.transparency.lambdaGamma, d.transparency.lambdaGamma);
  EXPECT_EQ(p.transparency.profile, d.transparency.profile);
  EXPECT_EQ(p.transparency.p, d.transparency.p);
  EXPECT_EQ(p.transparency.alphaInitialisation, d.transparency.alphaInitialisation);
  EXPECT_EQ(p.blendedOpacity, d.blendedOpacity);
  EXPECT_EQ(p.lic.spotSizePixels, d.lic.spotSizePixels);
  EXPECT_EQ(p.lic.iterations, d.lic.iterations);
  EXPECT_EQ(p.lic.contrast, d.lic.contrast);
  EXPECT_EQ(p.lic.silhouetteStrength, d.lic.silhouetteStrength);
  const render::PictureSetup picture = render::pictureFromOptions(values);
  EXPECT_EQ(picture.style, render::DisplayStyle::Smart);
  EXPECT_EQ(picture.view, render::ViewPreset::Anterior);
  EXPECT_EQ(picture.width, 800);
  EXPECT_EQ(picture.height, 600);
  EXPECT_EQ(picture.context, render::ContextKind::EglSurfaceless);
  const review::AutomaticCutaway search = review::automaticCutawayFromOptions(values);
  const review::AutomaticCutaway searchDefault;
  EXPECT_EQ(search.gridCells, searchDefault.gridCells);
  EXPECT_EQ(search.objectiveWidth, searchDefault.objectiveWidth);
  EXPECT_EQ(search.shapes, searchDefault.shapes);
  EXPECT_EQ(search.seed, searchDefault.seed);
}

TEST(CommandLine, PhantomDefaultsAreTheRecipesDefaults) {
  const pipeline::PhantomRecipe r = pipeline::phantomRecipeFromOptions(defaults("phantom"));
  const pipeline::PhantomRecipe d;
  EXPECT_EQ(r.style, d.style);
  EXPECT_EQ(r.variant, d.variant);
  EXPECT_EQ(r.shape, d.shape);
  EXPECT_EQ(r.size, d.size);
  EXPECT_EQ(r.spacingMm, d.spacingMm);
  EXPECT_EQ(r.orientation, d.orientation);
  EXPECT_EQ(r.tiltDeg, d.tiltDeg);
  EXPECT_EQ(r.vencCmS, d.vencCmS);
  EXPECT_EQ(r.peakVelocityCmS, d.peakVelocityCmS);
  EXPECT_EQ(r.snr, d.snr);
  EXPECT_EQ(r.eddyOrder, d.eddyOrder);
  EXPECT_EQ(r.eddyAmplitudeCmS, d.eddyAmplitudeCmS);
  EXPECT_EQ(r.foldOverRows, d.foldOverRows);
  EXPECT_EQ(r.seed, d.seed);
  EXPECT_EQ(r.frames, d.frames);
  EXPECT_EQ(r.rrIntervalMs, d.rrIntervalMs);
  EXPECT_EQ(r.airAroundBody, d.airAroundBody);
}

TEST(CommandLine, ImportOptionsReadAsTheImporterTakesThem) {
  const dicom::ImportOptions none = dicom::importOptionsFrom(defaults("import"));
  const dicom::ImportOptions d;
  EXPECT_EQ(none.vencOverrideCmS, d.vencOverrideCmS);
  EXPECT_EQ(none.permute, d.permute);
  EXPECT_EQ(none.flip, d.flip);
  EXPECT_EQ(none.magnitudeSeriesNumber, d.magnitudeSeriesNumber);
  const auto line = parse("import", {"in", "--out", "o", "--venc", "120", "--permute", "s,p,l",
                                     "--flip", "L,S", "--magnitude-series", "7"});
  const dicom::ImportOptions given = dicom::importOptionsFrom(line.options);
  EXPECT_EQ(given.vencOverrideCmS, (std::vector<double>{120, 120, 120}));
  EXPECT_EQ(given.permute, (std::array<int, 3>{2, 1, 0}));
  EXPECT_EQ(given.flip, (std::array<bool, 3>{true, false, true}));
  EXPECT_EQ(given.magnitudeSeriesNumber, 7);
  EXPECT_NE(refusal("import", {"in", "--out", "o", "--permute", "L,L,S"}).find("--permute"),
            std::string::npos);
  EXPECT_NE(refusal("info", {"in", "--flip", "X"}).find("--flip"), std::string::npos);
}

TEST(CommandLine, ParsesWhatAUserTypes) {
  const auto line = parse("phantom", {"--out=study", "--eddy-order", "-1", "--tilt-deg", "-5,0,10",
                                      "--snr", "20", "--snr", "30", "--no-air"});
  EXPECT_EQ(line.options.text("out"), "study");
  EXPECT_EQ(line.options.integer("eddy-order"), -1);  // a negative number is a value
  EXPECT_EQ(line.options.numbers("tilt-deg"), (std::vector<double>{-5, 0, 10}));
  EXPECT_EQ(line.options.number("snr"), 30);  // the later value wins
  EXPECT_TRUE(line.options.has("no-air"));
  EXPECT_TRUE(line.operands.empty());
  const auto render = parse("render", {"a.vtp", "--out", "x.png", "b.vtp", "--", "--odd.vtp"});
  EXPECT_EQ(render.operands, (std::vector<std::string>{"a.vtp", "b.vtp", "--odd.vtp"}));
}

TEST(CommandLine, RefusesWithTheOptionNamed) {
  EXPECT_NE(refusal("render", {"a.vtp", "--out", "x.png", "--bogus"}).find("--bogus"),
            std::string::npos);
  EXPECT_NE(refusal("render", {"a.vtp", "--out"}).find("--out"), std::string::npos);
  EXPECT_EQ(refusal("render", {"a.vtp"}), "render needs --out FILE.png");
  EXPECT_NE(refusal("render", {"--out", "x.png"}).find("render takes INPUT..., got 0"),
            std::string::npos);
  EXPECT_NE(refusal("info", {"a", "b"}).find("got 2 operands"), std::string::npos);
  EXPECT_EQ(refusal("render", {"a.vtp", "--out", "x.png", "--s", "1.5"}),
            "--s must be from 0 to 1, got 1.5");
  EXPECT_EQ(refusal("render", {"a.vtp", "--out", "x.png", "--size", "800.5x600"}),
            "--size takes whole pixels");
  EXPECT_EQ(refusal("render", {"a.vtp", "--out", "x.png", "--colour-range", "9,1"}),
            "--colour-range: LOW must be below HIGH");
  EXPECT_EQ(refusal("render", {"a.vtp", "--out", "x.png", "--style", "magic"}).rfind("--style", 0),
            0u);
  EXPECT_NE(refusal("process", {"in", "--out", "o", "--lambda2-level", "abc"}), "");
  // Another style's variant parses (it is a variant), and the recipe refuses it.
  const auto mixed = parse("phantom", {"--out", "p", "--variant", "xa-enhanced", "--style", "ge"});
  EXPECT_THROW(pipeline::phantomRecipeFromOptions(mixed.options), InputError);
}
