// Checkpoints: a run restarted from one continues bit for bit; a damaged,
// truncated, foreign or unfitting file is refused with a clear message.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "errors.hpp"
#include "scene/scene_loader.hpp"
#include "simulation/checkpoint_file.hpp"
#include "simulation/simulation.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;

namespace {

swell::LoadedScene load(const std::string& file,
                        const std::vector<swell::SetOverride>& overrides = {}) {
    return swell::load_scene(SWELL_SOURCE_DIR "/" + file, overrides);
}

fs::path temporary(const std::string& name) {
    return swell_test::scratch_folder() / name;
}

std::string bytes_of(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

// Everything that defines the state, compared exactly.
void expect_identical(const swell::Simulation& a, const swell::Simulation& b) {
    ASSERT_EQ(a.steps(), b.steps());
    EXPECT_EQ(a.time(), b.time());
    const auto& pa = a.particles();
    const auto& pb = b.particles();
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t i = 0; i < pa.size(); ++i) {
        ASSERT_EQ(pa.kind()[i], pb.kind()[i]) << "point " << i;
        ASSERT_EQ(pa.id()[i], pb.id()[i]) << "point " << i;
    }
    ASSERT_EQ(pa.columns().size(), pb.columns().size());
    for (const auto& [name, column] : pa.columns()) {
        const auto& other = pb.columns().at(name).values;
        for (std::size_t i = 0; i < column.values.size(); ++i)
            ASSERT_EQ(column.values[i], other[i]) << name << " of point " << i;
    }
    ASSERT_EQ(a.bodies().size(), b.bodies().size());
    for (std::size_t k = 0; k < a.bodies().size(); ++k) {
        const auto& sa = a.bodies()[k].state;
        const auto& sb = b.bodies()[k].state;
        EXPECT_EQ(sa.position, sb.position);
        EXPECT_EQ(sa.velocity, sb.velocity);
        EXPECT_EQ(sa.velocity_half, sb.velocity_half);
        EXPECT_EQ(sa.orientation, sb.orientation);
        EXPECT_EQ(sa.angular_velocity_body_half, sb.angular_velocity_body_half);
        EXPECT_EQ(a.bodies()[k].controller->report(), b.bodies()[k].controller->report());
    }
    EXPECT_EQ(a.point_ledger().to_fluid, b.point_ledger().to_fluid);
    EXPECT_EQ(a.point_ledger().removed, b.point_ledger().removed);
}

}  // namespace

// The channel scene holds every kind of state: inflow and free ghosts, walls,
// a body held until step 40 and controlled after it. A restart from step 20
// (held) or step 80 (controlled) ends exactly where the uninterrupted run ends.
class Restart : public ::testing::TestWithParam<int> {};

TEST_P(Restart, ContinuesBitForBit) {
    auto scene = load("tests/scenes/channel_body_2d.json");
    swell::Simulation whole(scene);
    while (!whole.finished())
        whole.step();
    ASSERT_GT(whole.point_ledger().to_fluid, 0);
    ASSERT_GT(whole.point_ledger().removed, 0);

    const fs::path file = temporary("restart_" + std::to_string(GetParam()) + ".checkpoint");
    {
        swell::Simulation first(scene);
        while (first.steps() < GetParam())
            first.step();
        first.write_checkpoint(file, scene.resolved);
    }
    swell::Simulation second(scene);
    second.restore_checkpoint(swell::read_checkpoint_file(file), file.string());
    EXPECT_EQ(second.steps(), GetParam());
    while (!second.finished())
        second.step();
    expect_identical(whole, second);
}

INSTANTIATE_TEST_SUITE_P(HeldAndControlled, Restart, ::testing::Values(20, 80));

// The same with the CFL step (/time/step_rule "cfl"): the checkpoint holds
// the last step taken, from which the next kick starts, so the restarted run
// chooses the same steps and ends on the same bits. The ceiling is above
// what the rule gives, so that every step is the rule's own.
TEST(RestartWithCflSteps, ContinuesBitForBit) {
    auto scene = load("tests/scenes/channel_body_2d.json",
                      {{"/time/step_rule", "cfl"}, {"/time/step", 0.005}});
    swell::Simulation whole(scene);
    std::vector<double> steps;
    while (!whole.finished()) {
        whole.step();
        steps.push_back(whole.time_step());
    }
    // The steps change from step to step and stay under the ceiling; the last one ends the run.
    ASSERT_GT(steps.size(), 20u);
    EXPECT_NE(steps[5], steps[15]);
    EXPECT_LT(*std::max_element(steps.begin(), steps.end()), 0.005);
    EXPECT_DOUBLE_EQ(whole.time(), 0.06);

    const fs::path file = temporary("restart_cfl.checkpoint");
    const std::int64_t at =
        static_cast<std::int64_t>(steps.size()) / 2;  // the body is free by then
    {
        swell::Simulation first(scene);
        while (first.steps() < at)
            first.step();
        first.write_checkpoint(file, scene.resolved);
    }
    swell::Simulation second(scene);
    second.restore_checkpoint(swell::read_checkpoint_file(file), file.string());
    while (!second.finished())
        second.step();
    expect_identical(whole, second);
}

// Determinism: every sum runs over a point's neighbours in cell order and the
// vectorised reductions combine their lanes in a fixed order, so the number of
// threads changes nothing, to the last bit. The quick surfing scene's first
// 60 steps (9,000 points: several blocks per thread, three sorts of the
// store, inflow and free boundary at work) and the whole channel scene
// (a body released and controlled) on 1 and on 2 threads.
void run_on_threads(swell::Simulation& s, int threads, std::int64_t steps) {
#ifdef _OPENMP
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
#else
    (void)threads;
#endif
    while (!s.finished() && s.steps() < steps)
        s.step();
#ifdef _OPENMP
    omp_set_num_threads(before);
#endif
}

TEST(Determinism, OneAndTwoThreadsGiveTheSameBits) {
#ifndef _OPENMP
    GTEST_SKIP() << "built without OpenMP";
#endif
    for (const auto& [file, steps] :
         {std::pair<std::string, std::int64_t>{"scenes/surfing/surfing_quick.json", 60},
          std::pair<std::string, std::int64_t>{"tests/scenes/channel_body_2d.json", 1000000}}) {
        SCOPED_TRACE(file);
        auto scene = load(file);
        swell::Simulation one(scene), two(scene);
        run_on_threads(one, 1, steps);
        run_on_threads(two, 2, steps);
        expect_identical(one, two);
    }
}

class DamagedCheckpoint : public ::testing::Test {
  protected:
    void SetUp() override {
        auto scene = load("tests/scenes/channel_body_2d.json");
        swell::Simulation s(scene);
        s.step();
        file = temporary("damaged.checkpoint");
        s.write_checkpoint(file, scene.resolved);
        good = bytes_of(file);
    }
    // The refusal's text, or "" when the bytes were accepted.
    static std::string refusal(const std::string& bytes) {
        try {
            swell::parse_checkpoint(bytes, "FILE");
            return "";
        } catch (const swell::InputError& e) {
            return e.what();
        }
    }
    fs::path file;
    std::string good;
};

TEST_F(DamagedCheckpoint, TheIntactFileIsAccepted) {
    EXPECT_EQ(refusal(good), "");
}

// Cut at every byte of the fixed header and the JSON header, then every 61st
// byte of the data and the last 16 bytes: always refused, always named.
TEST_F(DamagedCheckpoint, TruncationAtAnyByteIsRefused) {
    std::vector<std::size_t> cuts;
    const std::size_t header_end = 20 + good.find("}", 20) + 64;
    for (std::size_t n = 0; n < std::min(header_end, good.size()); ++n)
        cuts.push_back(n);
    for (std::size_t n = header_end; n < good.size(); n += 61)
        cuts.push_back(n);
    for (std::size_t n = good.size() - 16; n < good.size(); ++n)
        cuts.push_back(n);
    for (std::size_t n : cuts) {
        const std::string why = refusal(good.substr(0, n));
        ASSERT_NE(why, "") << "a file cut to " << n << " bytes was accepted";
        ASSERT_EQ(why.rfind("checkpoint FILE: ", 0), 0u) << why;
        ASSERT_TRUE(why.find("truncated") != std::string::npos ||
                    why.find("not a swell checkpoint") != std::string::npos ||
                    why.find("corrupt") != std::string::npos)
            << "cut to " << n << ": " << why;
    }
}

TEST_F(DamagedCheckpoint, AFlippedByteIsRefusedByTheChecksum) {
    for (std::size_t at : {good.size() / 2, good.size() - 9}) {
        std::string bad = good;
        bad[at] = static_cast<char>(bad[at] ^ 0x10);
        EXPECT_NE(refusal(bad).find("checksum does not match"), std::string::npos) << refusal(bad);
    }
}

TEST_F(DamagedCheckpoint, AForeignFileOrAnotherVersionIsRefused) {
    EXPECT_NE(refusal("{\"not\": \"a checkpoint\"}").find("not a swell checkpoint"),
              std::string::npos);
    std::string other = good;
    other[8] = 9;  // format version 9
    EXPECT_NE(refusal(other).find("format version 9, this swell reads version 1"),
              std::string::npos)
        << refusal(other);
}

TEST_F(DamagedCheckpoint, AScenesThatDoesNotFitIsRefused) {
    auto other = load("tests/scenes/inflow_jet_2d.json");
    swell::Simulation s(other);
    try {
        s.restore_checkpoint(swell::read_checkpoint_file(file), file.string());
        FAIL() << "accepted";
    } catch (const swell::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("does not fit this scene"), std::string::npos)
            << e.what();
    }
}
