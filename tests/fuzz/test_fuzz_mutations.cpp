// The loader, the solver, every report and the writer fed the corpus of
// project files and hundreds of thousands of mutations of them: bytes flipped,
// cut and spliced, numbers swapped for extremes, values for other types,
// nesting deepened. None may crash, trip a sanitizer, break a promise of the
// pipeline (fuzz/project_pipeline.h) or hang (CTest's timeout).
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "haulpath/scene/parallel_for.h"
#include "project_pipeline.h"

namespace fs = std::filesystem;
using haulpath::fuzz::PipelineOptions;
using haulpath::fuzz::run_pipeline;

namespace {

std::vector<std::string> corpus() {
    std::vector<std::string> files;
    for (const fs::path& dir : {fs::path(HAULPATH_TEST_DATA_DIR) / "project", fs::path(HAULPATH_TEST_DATA_DIR) / "cli"}) {
        for (const auto& entry : fs::directory_iterator(dir))
            if (entry.path().extension() == ".json") files.push_back(entry.path().string());
    }
    files.push_back(std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json");
    std::sort(files.begin(), files.end());
    std::vector<std::string> texts;
    for (const std::string& file : files) {
        std::ifstream in(file, std::ios::binary);
        texts.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    return texts;
}

// Numbers that break careless code: zero and its sign, the ends of the range
// of doubles, subnormals, the edges of the project's own ranges, integers past
// 2^53 and 2^63, and a number too large for a double.
const std::vector<std::string> kExtremes = {
    "0", "-0", "1", "-1", "1e308", "-1e308", "1.7976931348623157e308", "2.2250738585072014e-308", "5e-324",
    "-5e-324", "1e-200", "1e-22", "1e16", "-1e16", "3e13", "1e160", "1e6", "1000000.0000001", "-1000000.0000001",
    "1000", "1000.0000000001", "0.9999999999", "360", "-720", "2147483648", "9007199254740993",
    "18446744073709551616", "1e400", "-1e400", "0.1", "100000", "10001",
};

// Where each number starts and ends, outside strings.
std::vector<std::pair<std::size_t, std::size_t>> number_spans(const std::string& text) {
    std::vector<std::pair<std::size_t, std::size_t>> spans;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
            continue;
        }
        if (c == '"') {
            in_string = true;
        } else if (c == '-' || (c >= '0' && c <= '9')) {
            std::size_t end = i + 1;
            while (end < text.size() && std::string("0123456789.eE+-").find(text[end]) != std::string::npos) ++end;
            spans.emplace_back(i, end);
            i = end - 1;
        }
    }
    return spans;
}

class Mutator {
public:
    explicit Mutator(unsigned seed) : rng_(seed) {}

    std::string mutate(const std::vector<std::string>& corpus) {
        std::string text = corpus[pick(corpus.size())];
        const int rounds = 1 + static_cast<int>(pick(4));
        for (int r = 0; r < rounds; ++r) text = once(text, corpus);
        return text;
    }

private:
    std::size_t pick(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }

    std::string replace_number(const std::string& text, const std::string& with) {
        const auto spans = number_spans(text);
        if (spans.empty()) return text;
        const auto [begin, end] = spans[pick(spans.size())];
        return text.substr(0, begin) + with + text.substr(end);
    }

    std::string once(const std::string& text, const std::vector<std::string>& corpus) {
        static const std::string kBytes = "{}[]\":,0123456789.-e truenullfalse\\x\n";
        const std::size_t at = pick(text.size() + 1);
        // Half the mutations keep the file valid JSON with plausible numbers, so
        // that they reach the solver and the reports, not only the loader.
        if (pick(2) == 0) {
            std::ostringstream number;
            number.precision(static_cast<int>(1 + pick(17)));
            number << std::uniform_real_distribution<double>(-300.0, 300.0)(rng_) * (pick(4) == 0 ? 0.01 : 1.0);
            return replace_number(text, number.str());
        }
        switch (pick(9)) {
            case 0: return replace_number(text, kExtremes[pick(kExtremes.size())]);
            case 1: {  // one byte changed, dropped or added
                std::string t = text;
                const char c = kBytes[pick(kBytes.size())];
                const std::size_t kind = pick(3);
                if (kind == 0 && at < t.size()) t[at] = c;
                if (kind == 1 && at < t.size()) t.erase(at, 1);
                if (kind == 2) t.insert(at, 1, c);
                return t;
            }
            case 2: return text.substr(0, at);
            case 3: {  // a stretch repeated
                const std::size_t from = pick(text.size() + 1), length = pick(300);
                return text.substr(0, at) + text.substr(from, length) + text.substr(at);
            }
            case 4: {
                static const std::vector<std::string> kValues = {"null", "\"x\"", "[]", "{}", "true", "\"\"",
                                                                 "[1, 2]", "{\"a\": 1}", "-"};
                return replace_number(text, kValues[pick(kValues.size())]);
            }
            case 5: return replace_number(text, std::string(70, '[') + "1" + std::string(70, ']'));
            case 6: {  // a character of a key or name changed
                std::string t = text;
                const std::size_t quote = t.find('"', at);
                if (quote != std::string::npos && quote + 1 < t.size() && t[quote + 1] != '"')
                    t[quote + 1] = static_cast<char>('a' + pick(26));
                return t;
            }
            case 7: {  // the head of one file and the tail of another
                const std::string& other = corpus[pick(corpus.size())];
                return text.substr(0, at) + other.substr(std::min(pick(other.size() + 1), other.size()));
            }
            default: {
                std::string t = text;
                for (int k = 0; k < 4; ++k) t = replace_number(t, kExtremes[pick(kExtremes.size())]);
                return t;
            }
        }
    }

    std::mt19937_64 rng_;
};

struct Run {
    long inputs = 0;
    long loaded = 0;
    double slowest_s = 0.0;
    std::string slowest;
};

void feed(Run& run, const std::string& text, long index) {
    // ctest runs the shards side by side, one a core: a solve's own threads
    // would only contend with them.
    haulpath::set_worker_threads(1);
    PipelineOptions options;
    options.html = index % 250 == 0;
    options.sensitivity = index % 1000 == 0;
    const auto start = std::chrono::steady_clock::now();
    bool loaded = false;
    try {
        loaded = run_pipeline(text, options);
    } catch (const std::exception& error) {
        FAIL("input " << index << " broke the pipeline: " << std::string(error.what()) << "\n" << text.substr(0, 2000));
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++run.inputs;
    run.loaded += loaded ? 1 : 0;
    if (seconds > run.slowest_s) {
        run.slowest_s = seconds;
        run.slowest = text.substr(0, 200);
    }
}

void report(const Run& run) {
    MESSAGE(run.inputs << " inputs, " << run.loaded << " loaded as projects; slowest " << run.slowest_s * 1e3
                       << " ms (the sanitized build), starting: " << run.slowest);
}

void shard(int index, long inputs) {
    const std::vector<std::string> texts = corpus();
    REQUIRE(texts.size() >= 5);
    Mutator mutator(0x5eed0000u + static_cast<unsigned>(index));
    Run run;
    for (long i = 0; i < inputs; ++i) feed(run, mutator.mutate(texts), i);
    report(run);
    CHECK(run.loaded > inputs / 20);  // the mutations reach past the loader too
}

// Every corpus file, and each of its numbers replaced by each extreme value:
// the inputs numbered from 0 in that order, those of one residue mod 4 a shard.
void extremesShard(int index) {
    Run run;
    long input = 0;
    const auto mine = [&] { return input++ % 4 == index - 1; };
    for (const std::string& text : corpus()) {
        if (mine()) feed(run, text, input - 1);
        const auto spans = number_spans(text);
        for (std::size_t s = 0; s < spans.size(); ++s) {
            for (const std::string& extreme : kExtremes) {
                if (!mine()) continue;
                feed(run, text.substr(0, spans[s].first) + extreme + text.substr(spans[s].second), input - 1);
            }
        }
    }
    report(run);
    CHECK(run.inputs > 0);
}

}  // namespace

// The sweep in four shards, which ctest runs side by side.
TEST_CASE("every corpus file, and each of its numbers replaced by each extreme value, shard 1 of 4") { extremesShard(1); }
TEST_CASE("every corpus file, and each of its numbers replaced by each extreme value, shard 2 of 4") { extremesShard(2); }
TEST_CASE("every corpus file, and each of its numbers replaced by each extreme value, shard 3 of 4") { extremesShard(3); }
TEST_CASE("every corpus file, and each of its numbers replaced by each extreme value, shard 4 of 4") { extremesShard(4); }

// 100,000 mutations in four shards, which ctest runs side by side.
TEST_CASE("mutations, shard 1 of 4") { shard(1, 25000); }
TEST_CASE("mutations, shard 2 of 4") { shard(2, 25000); }
TEST_CASE("mutations, shard 3 of 4") { shard(3, 25000); }
TEST_CASE("mutations, shard 4 of 4") { shard(4, 25000); }
