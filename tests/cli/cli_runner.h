// Runs build/bin/quintess as a subprocess and captures its exit code, stdout and stderr.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace quintess::test {

struct CliResult {
    int exitCode = -1;
    std::string out, err;
};

inline std::string readTextFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// A path in a private temporary directory of this test program ("qt_<tag>_<pid>"), created.
inline std::filesystem::path tempPath(const std::string& tag, const std::string& name) {
    const std::filesystem::path d = std::filesystem::temp_directory_path() / ("qt_" + tag + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d / name;
}

/// `args` is appended to the binary path verbatim (quote paths with spaces yourself).
inline CliResult runQuintess(const std::string& args) {
    namespace fs = std::filesystem;
    static int counter = 0;
    const fs::path dir = fs::temp_directory_path();
    const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
    const std::string outPath = (dir / ("qt_cli_out_" + tag)).string();
    const std::string errPath = (dir / ("qt_cli_err_" + tag)).string();
    const std::string cmd = std::string(QUINTESS_CLI) + " " + args + " >" + outPath + " 2>" + errPath;
    const int status = std::system(cmd.c_str());
    CliResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = readTextFile(outPath);
    r.err = readTextFile(errPath);
    fs::remove(outPath);
    fs::remove(errPath);
    return r;
}

} // namespace quintess::test
