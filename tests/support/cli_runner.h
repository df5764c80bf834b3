#pragma once
// Runs the built haulpath-cli as a user does and captures what it prints.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "test_files.h"

namespace haulpath::test {

namespace fs = std::filesystem;

struct CliResult {
    int exit_code = -1;
    std::string out;
    std::string err;
};

inline std::string fixture(const std::string& name) { return std::string(HAULPATH_TEST_DATA_DIR) + "/cli/" + name; }

// Single quotes pass everything through the shell literally; a quote inside
// becomes '\''.
inline std::string shell_quote(const std::string& text) {
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

// Capture files unique to this process and call, removed again afterwards.
inline fs::path capture_path(const char* stream) {
    static int calls = 0;
    const std::string name =
        "haulpath_test_cli_" + std::to_string(getpid()) + "_" + std::to_string(++calls) + "." + stream;
    return fs::temp_directory_path() / name;
}

inline CliResult run_cli(const std::vector<std::string>& args) {
    const fs::path out_path = capture_path("out");
    const fs::path err_path = capture_path("err");
    std::string command = shell_quote(HAULPATH_CLI_PATH);
    for (const std::string& arg : args) command += " " + shell_quote(arg);
    command += " >" + shell_quote(out_path.string()) + " 2>" + shell_quote(err_path.string()) + " </dev/null";

    const int status = std::system(command.c_str());
    CliResult result;
    if (status != -1 && WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    result.out = read_file(out_path);
    result.err = read_file(err_path);
    fs::remove(out_path);
    fs::remove(err_path);
    return result;
}

}  // namespace haulpath::test
