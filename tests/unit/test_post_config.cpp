// The [post] table (the decks' dump pair): strict like the other tables, and echoed for a resumed run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/config.h"

using namespace sid;

namespace {

std::string write_config(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "sid_post_config_tests";
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

// Lines 1-10, then [post] at line 11.
const char* kBase = R"([domain]
length = 0.05
width = 0.02
height = 0.05
[[species]]
name = "base"
[generate]
count = 10
[run]
steps = 10
)";

std::string error_of(const std::string& name, const std::string& post) {
  try {
    load_config(write_config(name, std::string(kBase) + post));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(PostConfig, ReadsAndEchoes) {
  const RunConfig c = load_config(
      write_config("post.toml", std::string(kBase) + "[post]\nevery = 250\nframe = \"authors\"\n"));
  ASSERT_TRUE(c.post.has_value());
  EXPECT_EQ(c.post->every, 250u);
  EXPECT_EQ(c.post->axes, PostAxes::kAuthors);
  const RunConfig d = load_config(write_config("post_echo.toml", config_echo(c)));
  ASSERT_TRUE(d.post.has_value());
  EXPECT_EQ(d.post->every, 250u);
  EXPECT_EQ(d.post->axes, PostAxes::kAuthors);
  EXPECT_FALSE(load_config(write_config("nopost.toml", kBase)).post.has_value());
}

TEST(PostConfig, StrictErrorsNameFileLineAndKey) {
  std::string e = error_of("unknown.toml", "[post]\nevery = 5\nstride = 3\n");
  EXPECT_NE(e.find("unknown.toml:13"), std::string::npos) << e;
  EXPECT_NE(e.find("[post] stride: unknown key"), std::string::npos) << e;
  e = error_of("type.toml", "[post]\nevery = \"often\"\n");
  EXPECT_NE(e.find("type.toml:12"), std::string::npos) << e;
  EXPECT_NE(e.find("[post] every: expected an integer"), std::string::npos) << e;
  e = error_of("frame.toml", "[post]\nevery = 5\nframe = \"lab\"\n");
  EXPECT_NE(e.find("frame.toml:13"), std::string::npos) << e;
  EXPECT_NE(e.find("[post] frame: must be \"sid\""), std::string::npos) << e;
  e = error_of("negative.toml", "[post]\nevery = -5\n");
  EXPECT_NE(e.find("[post] every: must be >= 0"), std::string::npos) << e;
  // No impact, so no sensor grid to take the interval from.
  e = error_of("every.toml", "[post]\nframe = \"sid\"\n");
  EXPECT_NE(e.find("[post] every: missing value"), std::string::npos) << e;
}
