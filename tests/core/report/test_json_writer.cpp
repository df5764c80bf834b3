// The JSON writer against nlohmann::json's own dump(2) of the same values,
// built as a tree: every report written as it goes must read, byte for byte,
// as the tree would have been written.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "haulpath/report/json_writer.h"

using haulpath::JsonWriter;
using Json = nlohmann::ordered_json;

namespace {

std::string dumped(const Json& tree) { return tree.dump(2, ' ', false, Json::error_handler_t::replace); }

// Random values, each written to the writer and added to the tree alike.
class Both {
public:
    explicit Both(unsigned seed) : rng_(seed) {}

    double number() {
        switch (pick(6)) {
            case 0: {  // any bit pattern: subnormals, huge, NaN and the infinities among them
                const std::uint64_t bits = rng_();
                double x;
                std::memcpy(&x, &bits, sizeof x);
                return x;
            }
            case 1: {
                static const double kEdges[] = {0.0, -0.0, 1.0, -1.0, 0.1, 1e15, 1e16, 1e21, 1e-5, 1e-7,
                                                5e-324, std::numeric_limits<double>::max(), 1.0 / 3.0,
                                                std::numeric_limits<double>::infinity(), std::nan("")};
                return kEdges[pick(sizeof kEdges / sizeof kEdges[0])];
            }
            case 2: return static_cast<double>(static_cast<std::int64_t>(rng_() % 2000001) - 1000000);
            default: return std::uniform_real_distribution<double>(-1e6, 1e6)(rng_) * std::pow(10.0, -static_cast<int>(pick(12)));
        }
    }

    std::string text() {
        static const std::string kPieces[] = {"a", "Z", " ", "\"", "\\", "/", "\n", "\t", "\x01", "\x1f", "\x7f",
                                              "\xc3\xa9", "\xe2\x86\x92", "\xf0\x9f\x9a\x9a", "\xff", "\xc3", "\x80",
                                              "route", "0"};
        std::string s;
        const std::size_t n = pick(8);
        for (std::size_t i = 0; i < n; ++i) s += kPieces[pick(sizeof kPieces / sizeof kPieces[0])];
        return s;
    }

    // One value of any kind, at most `depth` containers deep.
    void value(JsonWriter& w, Json& tree, int depth) {
        switch (pick(depth > 0 ? 9 : 7)) {
            case 0: w.null(); tree = nullptr; return;
            case 1: { const bool b = pick(2) == 1; w.value(b); tree = b; return; }
            case 2: { const double x = number(); w.value(x); tree = x; return; }
            case 3: { const int i = static_cast<int>(rng_()); w.value(i); tree = i; return; }
            case 4: { const std::size_t u = pick(2) ? rng_() : std::numeric_limits<std::size_t>::max(); w.value(u); tree = u; return; }
            case 5: { const std::int64_t i = pick(2) ? std::numeric_limits<std::int64_t>::min() : static_cast<std::int64_t>(rng_()); w.value(i); tree = i; return; }
            case 6: { const std::string s = text(); w.value(s); tree = s; return; }
            case 7: {
                w.begin_object();
                tree = Json::object();
                const std::size_t n = pick(5);
                for (std::size_t k = 0; k < n; ++k) {
                    const std::string name = "key_" + std::to_string(k);
                    w.key(name.c_str());
                    value(w, tree[name], depth - 1);
                }
                w.end_object();
                return;
            }
            default: {
                w.begin_array();
                tree = Json::array();
                const std::size_t n = pick(5);
                for (std::size_t k = 0; k < n; ++k) {
                    tree.push_back(nullptr);
                    value(w, tree.back(), depth - 1);
                }
                w.end_array();
                return;
            }
        }
    }

private:
    std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
    std::mt19937_64 rng_;
};

}  // namespace

TEST_CASE("the writer's text is nlohmann's dump(2) of the same values, for values of every kind") {
    for (unsigned seed = 1; seed <= 3000; ++seed) {
        Both both(seed);
        JsonWriter w;
        Json tree;
        both.value(w, tree, 4);
        const std::string expected = dumped(tree);
        REQUIRE_MESSAGE(w.text() == expected, "seed " << seed);
    }
}

TEST_CASE("empty containers, nested ones and members in order read as nlohmann writes them") {
    JsonWriter w;
    w.begin_object();
    w.key("empty_object").begin_object();
    w.end_object();
    w.key("empty_array").begin_array();
    w.end_array();
    w.key("list").begin_array();
    w.begin_array();
    w.end_array();
    w.value(1.5);
    w.begin_object();
    w.key("z").value("last");
    w.key("a").value(true);
    w.end_object();
    w.end_array();
    w.key("whole").value(5.0);
    w.key("count").value(std::size_t{3});
    w.key("none").value(std::nan(""));
    w.end_object();
    CHECK(w.text() == "{\n"
                      "  \"empty_object\": {},\n"
                      "  \"empty_array\": [],\n"
                      "  \"list\": [\n"
                      "    [],\n"
                      "    1.5,\n"
                      "    {\n"
                      "      \"z\": \"last\",\n"
                      "      \"a\": true\n"
                      "    }\n"
                      "  ],\n"
                      "  \"whole\": 5.0,\n"
                      "  \"count\": 3,\n"
                      "  \"none\": null\n"
                      "}");
}

TEST_CASE("a name with a quote, a control character or a stray byte is escaped or replaced, never dropped") {
    JsonWriter w;
    w.begin_array();
    w.value(std::string("Pit \"A\"\tnorth"));
    w.value(std::string("caf\xc3\xa9"));
    w.value(std::string("bad \xff byte"));
    w.end_array();
    CHECK(w.text() == "[\n  \"Pit \\\"A\\\"\\tnorth\",\n  \"caf\xc3\xa9\",\n  \"bad \xef\xbf\xbd byte\"\n]");
}
