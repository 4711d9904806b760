#pragma once
// Helpers shared by the test suites: temporary files, the shared datasets.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "pvr/core/error.hpp"
#include "pvr/io/binary_data.hpp"

// Defined by the AddressSanitizer runtime, which only the asan.* copy of the
// unit tests links (the test objects are the same in both).
extern "C" void __asan_init() __attribute__((weak));

namespace pvr::test {

// Whether this test runs against libpvr_sanitized (ASan + UBSan).
inline bool under_sanitizers() { return &__asan_init != nullptr; }

inline std::string data_dir() {
  if (const char* env = std::getenv("PVR_DATA_DIR")) return env;
  return PVR_TEST_DATA_DIR;
}

// Path of a file under ../shared/data (CI always has it beside the clone).
inline std::string shared_data(const std::string& relative) {
  const std::string p = data_dir() + "/" + relative;
  if (!std::filesystem::exists(p)) ADD_FAILURE() << "shared dataset missing: " << p << " (set PVR_DATA_DIR)";
  return p;
}

struct CommandResult {
  int exit_code;
  std::string output;  // stdout and stderr
};

// Runs a shell command, capturing stdout and stderr together.
inline CommandResult run_command(const std::string& command) {
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// A fresh directory per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() / ("pvr-test-" + std::string(info->test_suite_name()) + "-" +
                                                      info->name() + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string path() const { return path_.string(); }
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string p = file(name);
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  std::string write(const std::string& name, const std::vector<std::uint8_t>& bytes) const {
    return write(name, std::string(bytes.begin(), bytes.end()));
  }

 private:
  std::filesystem::path path_;
};

// Runs f, expecting an ErrorType whose one-line message contains every fragment.
template <class ErrorType, class F>
void expect_error_of(F&& f, const std::vector<std::string>& fragments) {
  try {
    f();
    ADD_FAILURE() << "expected an error containing '" << fragments.front() << "'";
  } catch (const ErrorType& e) {
    const std::string what = e.what();
    for (const auto& fragment : fragments) {
      EXPECT_NE(what.find(fragment), std::string::npos) << "message: " << what << "\nmissing: " << fragment;
    }
    EXPECT_EQ(what.find('\n'), std::string::npos) << "message is not one line: " << what;
  }
}

// Runs f, expecting an InputError whose message contains every fragment.
template <class F>
void expect_input_error(F&& f, const std::vector<std::string>& fragments) {
  expect_error_of<InputError>(std::forward<F>(f), fragments);
}

// v's bytes appended to out in the given byte order (a binary file's contents).
template <class T>
void append_bytes(std::string& out, T v, ByteOrder order) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if ((order == ByteOrder::Big) != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

}  // namespace pvr::test
