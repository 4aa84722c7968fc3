// Scene loading: the embedded default equals the schema defaults, resolved
// scenes round-trip, overrides apply with the same validation, errors name
// the key.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "scenario/loader.hpp"
#include "scenario/schema.hpp"
#include "scenario/writer.hpp"

namespace {
using semta::ConfigError;
using namespace semta::scenario;

std::string message_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_scene(text, "bad.toml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(UnitScene, EmbeddedDefaultEqualsSchemaDefaults) {
  const Scene loaded = load_default_scene();
  EXPECT_EQ(write_scene_toml(loaded, ""), write_scene_toml(Scene{}, ""));
}

TEST(UnitScene, DefaultFileDocumentsEveryKey) {
  const std::string text(default_scene_text());
  Scene s;
  for (const auto& k : bind_schema(s)) {
    EXPECT_NE(text.find("\n" + k.name + " = "), std::string::npos) << k.qualified();
    EXPECT_FALSE(k.doc.empty()) << k.qualified();
    EXPECT_FALSE(k.unit.empty()) << k.qualified();
  }
}

TEST(UnitScene, ResolvedSceneRoundTrips) {
  const Scene a = load_default_scene({"radar.prf=8000", "target.rcs.rcs_model=\"constant\"", "simulation.seed=99"});
  const std::string text = write_scene_toml(a, "resolved");
  const Scene b = parse_scene(text, "resolved.toml");
  EXPECT_EQ(write_scene_toml(b, ""), write_scene_toml(a, ""));
  EXPECT_DOUBLE_EQ(b.radar.prf, 8000.0);
  EXPECT_EQ(b.rcs.rcs_model, RcsModelType::constant);
  EXPECT_EQ(b.simulation.seed, 99);
}

TEST(UnitScene, PartialFileTakesDefaults) {
  const Scene s = parse_scene("[radar]\nn_p = 32\n", "partial.toml");
  EXPECT_EQ(s.radar.n_p, 32);
  EXPECT_DOUBLE_EQ(s.radar.f_c, Scene{}.radar.f_c);
}

TEST(UnitScene, BareWordOverrideIsAString) {
  const Scene s = load_default_scene({"radar.r_win=taylor", "radar.detect_type=threshold"});
  EXPECT_EQ(s.radar.r_win, Window::taylor);
  EXPECT_EQ(s.radar.detect_type, Detector::threshold);
}

TEST(UnitScene, ChoicesAreCaseInsensitiveAndCanonical) {
  const Scene s = parse_scene("[radar]\ndetect_type = \"cfar\"\n[simulation]\nsave_format = [\"SVG\", \"png\"]\n", "x.toml");
  EXPECT_EQ(s.radar.detect_type, Detector::cfar);
  EXPECT_EQ(s.simulation.save_format, (std::vector{FigureFormat::svg, FigureFormat::png}));
  // The resolved dump writes the canonical word.
  const std::string text = write_scene_toml(s, "");
  EXPECT_NE(text.find("detect_type = \"CFAR\""), std::string::npos) << text;
  EXPECT_NE(text.find("save_format = [\"svg\", \"png\"]"), std::string::npos) << text;
}

TEST(UnitScene, OverrideIsValidatedAndNamed) {
  const std::string m = message_of("", {"radar.prf=-5"});
  EXPECT_NE(m.find("--set radar.prf=-5"), std::string::npos) << m;
  EXPECT_NE(m.find("[radar] prf"), std::string::npos) << m;
  EXPECT_NE(m.find("> 0"), std::string::npos) << m;
}

TEST(UnitScene, MisspeltKeySuggestsTheRightOne) {
  const std::string m = message_of("[radar]\n\npfr = 5000\n");
  EXPECT_EQ(m, "bad.toml:3: unknown key [radar] pfr (did you mean prf?)");
}

TEST(UnitScene, KeyInWrongSectionPointsAtItsSection) {
  const std::string m = message_of("[radar]\nalt = 500\n");
  EXPECT_NE(m.find("did you mean [target.trajectory] alt?"), std::string::npos) << m;
}

TEST(UnitScene, ErrorsAreOneLine) {
  for (const auto& m : {message_of("[radar]\nf_s = 1e6\n"), message_of("[radar\n"), message_of("", {"x=1"})})
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

}  // namespace
