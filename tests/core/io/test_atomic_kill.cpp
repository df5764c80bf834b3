// The atomic writer under SIGKILL: a child process rewrites one file over and
// over, alternating two contents of a few megabytes, and is killed at random
// moments. The file must always be whole (one content or the other, never a
// mix, never missing), and the temporaries the killed writers left must go
// with the next write by another process, while a living process's stays.
#include <doctest/doctest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "temp_dir.h"
#include "haulpath/io/atomic_file.h"
#include "test_files.h"

using haulpath::test::read_file;

namespace {

namespace fs = std::filesystem;
using haulpath::test::TempDir;
using Clock = std::chrono::steady_clock;

constexpr int kKills = 300;
constexpr double kTimeBudgetS = 14.0;  // stop early on a slow machine, well inside the ~20 s a test may take
constexpr int kMinKills = 60;
constexpr unsigned kSeed = 20261216;
constexpr const char* kTempPrefix = ".site.json.tmp-";

// `size` bytes that differ from any other seed's at every kilobyte, so a mix of
// two contents, or a short one, never equals either.
std::string contents(std::size_t size, unsigned seed) {
    std::string text(size, '\0');
    std::mt19937 bytes(seed);
    for (char& c : text) c = static_cast<char>('a' + bytes() % 26);
    std::string mark = "#" + std::to_string(seed) + "#";
    mark.resize(16, '#');
    for (std::size_t at = 0; at + mark.size() < size; at += 1024) text.replace(at, mark.size(), mark);
    return text;
}

std::vector<std::string> temporaries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind(kTempPrefix, 0) == 0) names.push_back(name);
    }
    return names;
}

// Runs `write` in a child process and reaps it; the child's exit status (or
// -1 when killed), its PID in `pid` when asked.
template <class Write>
int in_child(Write write, pid_t* pid = nullptr) {
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (pid) *pid = child;
    if (child == 0) {
        try {
            write();
        } catch (...) {
            ::_exit(3);
        }
        ::_exit(0);
    }
    int status = 0;
    REQUIRE(::waitpid(child, &status, 0) == child);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("a writer killed at any moment leaves the whole old file or the whole new one") {
    TempDir dir("haulpath-kill");
    const std::string target = dir / "site.json";
    const std::string first = contents(3u << 20, 1), second = contents(2u << 20, 2);
    haulpath::write_file_atomically(target, first, "save");

    // Kill delays up to a few writes long, so kills land before, inside and
    // between writes, and the content switches often.
    const Clock::time_point timing = Clock::now();
    for (int i = 0; i < 4; ++i) haulpath::write_file_atomically(target, i % 2 ? first : second, "save");
    const auto write_us = std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - timing).count() / 4;
    std::mt19937 rng(kSeed);
    std::uniform_int_distribution<long> delay_us(0, 3 * write_us + 2000);

    int kills = 0, torn = 0, missing = 0, switches = 0, kills_leaving_temporaries = 0, child_errors = 0;
    std::size_t most_temporaries = 0;
    std::string last = read_file(target);
    const Clock::time_point start = Clock::now();
    while (kills < kKills && std::chrono::duration<double>(Clock::now() - start).count() < kTimeBudgetS) {
        const pid_t child = ::fork();
        REQUIRE(child >= 0);
        if (child == 0) {
            try {
                for (unsigned n = 0;; ++n) haulpath::write_file_atomically(target, n % 2 ? first : second, "save");
            } catch (...) {
                ::_exit(3);
            }
        }
        ::usleep(static_cast<useconds_t>(delay_us(rng)));
        ::kill(child, SIGKILL);
        int status = 0;
        REQUIRE(::waitpid(child, &status, 0) == child);
        if (!WIFSIGNALED(status)) ++child_errors;
        ++kills;

        if (!fs::exists(target)) {
            ++missing;
            continue;
        }
        const std::string now = read_file(target);
        if (now != first && now != second) ++torn;
        if (now != last) ++switches;
        last = now;
        const std::size_t left = temporaries(dir.path()).size();
        if (left > 0) ++kills_leaving_temporaries;
        most_temporaries = std::max(most_temporaries, left);
    }
    const double elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
    MESSAGE(kills << " kills in " << elapsed_s << " s (a write took " << write_us << " us): " << torn << " torn, "
                  << missing << " missing, " << switches << " content switches, " << kills_leaving_temporaries
                  << " kills left a temporary (at most " << most_temporaries << " at once)");
    CHECK(child_errors == 0);
    CHECK(kills >= kMinKills);
    CHECK(torn == 0);
    CHECK(missing == 0);
    // Otherwise the test proved nothing: kills landed inside writes and between them.
    CHECK(switches > 0);
    CHECK(kills_leaving_temporaries > 0);
    // Each write clears the dead writers' temporaries first, so they never pile up.
    CHECK(most_temporaries <= 2);

    // Beside what the kills left: a temporary of a living process (this one's
    // PID) and one of a writer known dead. A fresh process writes once.
    const std::string live = kTempPrefix + std::to_string(::getpid()) + "-LiVe01";
    std::ofstream(dir / live) << "a write in progress";
    pid_t dead = 0;
    REQUIRE(in_child([] {}, &dead) == 0);
    std::ofstream(dir / (kTempPrefix + std::to_string(dead) + "-DeAd01")) << "partial";
    const std::size_t before = temporaries(dir.path()).size();
    CHECK(in_child([&] { haulpath::write_file_atomically(target, first, "save"); }) == 0);
    MESSAGE("the fresh write removed " << before - 1 << " temporaries of dead writers");
    CHECK(read_file(target) == first);
    CHECK(temporaries(dir.path()) == std::vector<std::string>{live});
}
