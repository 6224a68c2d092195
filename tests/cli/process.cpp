#include "process.hpp"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <poll.h>
#include <spawn.h>
#include <sstream>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace nvis_test {

namespace {

std::vector<char*> argv_of(std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  return argv;
}

pid_t spawn(const std::vector<std::string>& args, posix_spawn_file_actions_t& actions) {
  std::vector<std::string> full{NVIS_PROGRAM};
  full.insert(full.end(), args.begin(), args.end());
  auto argv = argv_of(full);
  pid_t pid;
  if (posix_spawn(&pid, NVIS_PROGRAM, &actions, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("cannot start " NVIS_PROGRAM);
  return pid;
}

int exit_code_of(pid_t pid, double* cpu_seconds = nullptr) {
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0)
    if (errno != EINTR) return -1;
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  if (cpu_seconds) *cpu_seconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

RunResult run_nvis(const std::vector<std::string>& args, const std::string& input,
                   const std::optional<std::string>& output_path) {
  char dir_template[] = "/tmp/nvis_cli_test_XXXXXX";
  if (!mkdtemp(dir_template)) throw std::runtime_error("cannot make a temporary directory");
  const std::string dir = dir_template, in = dir + "/in", out = dir + "/out", err = dir + "/err";
  std::ofstream(in, std::ios::binary) << input;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, in.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, output_path.value_or(out).c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  const pid_t pid = spawn(args, actions);
  posix_spawn_file_actions_destroy(&actions);
  double cpu = 0;
  const int code = exit_code_of(pid, &cpu);
  RunResult result{code, slurp(out), slurp(err), cpu};
  for (const auto& f : {in, out, err}) std::remove(f.c_str());
  rmdir(dir.c_str());
  return result;
}

std::vector<std::string> query_lines(const std::vector<std::string>& lines, const std::vector<std::string>& args) {
  std::string input;
  for (const auto& l : lines) input += l + '\n';
  std::vector<std::string> full{"query"};
  full.insert(full.end(), args.begin(), args.end());
  const RunResult r = run_nvis(full, input);
  if (r.exit_code != 0) throw std::runtime_error("nvis query exited with " + std::to_string(r.exit_code) + ": " + r.errors);
  return split_lines(r.output);
}

Conversation::Conversation(const std::vector<std::string>& args) {
  std::signal(SIGPIPE, SIG_IGN);  // a dead child must fail the test, not kill it
  int in[2], out[2];
  if (pipe(in) != 0 || pipe(out) != 0) throw std::runtime_error("cannot make pipes");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  for (int fd : {in[0], in[1], out[0], out[1]}) posix_spawn_file_actions_addclose(&actions, fd);
  pid_ = spawn(args, actions);
  posix_spawn_file_actions_destroy(&actions);
  close(in[0]);
  close(out[1]);
  to_child_ = in[1];
  from_child_ = out[0];
}

Conversation::~Conversation() {
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    finish();
  }
  if (from_child_ >= 0) close(from_child_);
}

void Conversation::send(const std::string& line) {
  const std::string data = line + '\n';
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = write(to_child_, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("cannot write to nvis query");
    done += static_cast<std::size_t>(n);
  }
}

std::optional<std::string> Conversation::receive(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (pending_.find('\n') == std::string::npos) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    pollfd p{from_child_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
    char buffer[4096];
    const ssize_t n = read(from_child_, buffer, sizeof buffer);
    if (n == 0) return std::nullopt;
    if (n > 0) pending_.append(buffer, static_cast<std::size_t>(n));
  }
  const std::size_t end = pending_.find('\n');
  std::string line = pending_.substr(0, end);
  pending_.erase(0, end + 1);
  return line;
}

int Conversation::finish() {
  if (to_child_ >= 0) close(to_child_);
  to_child_ = -1;
  const int code = pid_ > 0 ? exit_code_of(pid_) : -1;
  pid_ = -1;
  return code;
}

}  // namespace nvis_test
