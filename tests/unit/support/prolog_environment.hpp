#pragma once
// Starts the embedded Prolog once for a test executable, on the main thread
// (the thread gtest runs tests on), and loads the given test files.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "prolog/runtime.hpp"

namespace indigologd::testing {

class PrologEnvironment : public ::testing::Environment {
public:
    explicit PrologEnvironment(std::vector<std::string> files) : files_(std::move(files)) {}
    void SetUp() override {
        prolog::Runtime::initialize("indigologd-tests");
        if (!files_.empty()) prolog::Runtime::load_user_files(files_);
    }

private:
    std::vector<std::string> files_;
};

inline std::string source_path(const std::string& relative) {
    return std::string(TEST_SOURCE_DIR) + "/" + relative;
}

}  // namespace indigologd::testing
