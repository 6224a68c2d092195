#pragma once
// Running the nvis program from a test: a whole input at once (run_nvis), or
// a conversation over pipes, one line at a time (Conversation).
#include <chrono>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace nvis_test {

struct RunResult {
  int exit_code;  // -1 when the program did not exit normally
  std::string output;
  std::string errors;
  double cpu_seconds = 0;  // the program's user and system CPU time
};

// Runs NVIS_PROGRAM with `args`, `input` on its standard input; its standard
// output goes to `output_path` instead of RunResult::output when given.
RunResult run_nvis(const std::vector<std::string>& args, const std::string& input,
                   const std::optional<std::string>& output_path = std::nullopt);

// The output lines of `nvis query args...` for the input lines.
std::vector<std::string> query_lines(const std::vector<std::string>& lines, const std::vector<std::string>& args = {});

class Conversation {
 public:
  explicit Conversation(const std::vector<std::string>& args);
  ~Conversation();
  Conversation(const Conversation&) = delete;
  Conversation& operator=(const Conversation&) = delete;

  void send(const std::string& line);
  // The next output line, or nullopt if none came within the timeout.
  std::optional<std::string> receive(std::chrono::milliseconds timeout);
  // Closes the program's input and returns its exit code.
  int finish();

 private:
  pid_t pid_ = -1;
  int to_child_ = -1;
  int from_child_ = -1;
  std::string pending_;
};

}  // namespace nvis_test
