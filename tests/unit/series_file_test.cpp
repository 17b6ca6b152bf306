// The append-only series files: rows whole, and a resume that cuts a file
// back to its length at the checkpoint (rows after it, a partial last row)
// or refuses, naming the file, when the file is not the one recorded.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "errors.hpp"
#include "output/sample_schedule.hpp"
#include "output/series_file.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;

namespace {

std::string contents(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

void append_raw(const fs::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary | std::ios::app);
    out << text;
}

std::string refusal(const fs::path& file, const std::string& header,
                    const swell::SeriesLengths& lengths) {
    try {
        swell::SeriesFile f(file, header, lengths);
        return "";
    } catch (const swell::InputError& e) {
        return e.what();
    }
}

}  // namespace

TEST(SeriesFile, RowsFollowTheHeaderAndTheLengthIsRecorded) {
    const fs::path file = swell_test::scratch_folder() / "series.csv";
    swell::SeriesLengths lengths;
    {
        swell::SeriesFile f(file, "time,x", std::nullopt);
        f.write_row("0,1");
        f.write_row("0.5,2");
        f.record(lengths);
    }
    EXPECT_EQ(contents(file), "time,x\n0,1\n0.5,2\n");
    EXPECT_EQ(lengths.at("series.csv"), 17u);
}

TEST(SeriesFile, AResumeCutsTheRowsAfterTheCheckpointAndAPartialRow) {
    const fs::path file = swell_test::scratch_folder() / "probes.csv";
    swell::SeriesLengths at_checkpoint;
    {
        swell::SeriesFile f(file, "time,x", std::nullopt);
        f.write_row("0,1");
        f.record(at_checkpoint);
        f.write_row("0.5,2");  // after the checkpoint
    }
    append_raw(file, "1,3");  // a row cut short by a crash
    {
        swell::SeriesFile f(file, "time,x", at_checkpoint);
        f.write_row("0.5,2");
        f.write_row("1,3");
    }
    EXPECT_EQ(contents(file), "time,x\n0,1\n0.5,2\n1,3\n");
}

TEST(SeriesFile, AResumeRefusesAFileThatIsNotTheOneRecorded) {
    const fs::path folder = swell_test::scratch_folder();
    const fs::path file = folder / "board.csv";
    {
        swell::SeriesFile f(file, "time,x", std::nullopt);
        f.write_row("0,1");
    }
    const std::string text = contents(file);  // 11 bytes
    EXPECT_NE(refusal(file, "time,x", {{"board.csv", 40}})
                  .find("cannot resume " + file.string() +
                        ": expected at least 40 bytes (its length at the checkpoint), found 11"),
              std::string::npos);
    EXPECT_NE(refusal(file, "time,y", {{"board.csv", 11}})
                  .find("expected it to start with the header 'time,y'"),
              std::string::npos);
    EXPECT_NE(refusal(file, "time,x", {{"board.csv", 9}}).find("expected a row to end at byte 9"),
              std::string::npos);
    EXPECT_NE(refusal(file, "time,x", {{"series.csv", 11}}).find("records no length for it"),
              std::string::npos);
    EXPECT_NE(refusal(folder / "missing.csv", "time,x", {{"missing.csv", 11}})
                  .find("expected the series file of the interrupted run, found none"),
              std::string::npos);
    EXPECT_EQ(contents(file), text) << "a refused resume changed the file";
}

// A resumed writer's next sample time is the one the uninterrupted writer
// reached by adding `every` step after step, to the last bit.
TEST(SampleSchedule, AResumeStartsAtTheUninterruptedRunsNextTime) {
    for (const double every : {0.0, 0.005, 0.01, 1.0 / 3.0}) {
        const double dt = 0.0005, slack = 1e-9 * dt;
        double next = 0;
        for (int step = 0; step <= 2000; ++step) {
            const double time = step * dt;
            if (time + slack >= next && every > 0)
                while (next <= time + slack)
                    next += every;
            ASSERT_EQ(swell::next_sample_time(every, time, slack), next)
                << "every " << every << ", step " << step;
        }
    }
}
