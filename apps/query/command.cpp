#include "query/command.hpp"

#include <cerrno>
#include <cstring>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include "query/op.hpp"
#include "query/serve.hpp"

namespace nvis::cli {

void add_query_command(CLI::App& app) {
  auto* command = app.add_subcommand("query", "Answer JSON Lines queries (ops: " + query::op_names() +
                                                  ") from standard input on standard output, one line each");
  auto kernel_name = std::make_shared<std::string>("filtered");
  command->add_option("--kernel", *kernel_name, "Kernel for queries without a \"kernel\" member")
      ->check(CLI::IsMember({"double", "filtered", "exact"}))
      ->capture_default_str();
  command->callback([kernel_name] {
    const std::map<std::string, query::Kernel> kernels{
        {"double", query::Kernel::Double}, {"filtered", query::Kernel::Filtered}, {"exact", query::Kernel::Exact}};
    // Answers are flushed one by one, so stdio synchronisation buys nothing.
    std::ios::sync_with_stdio(false);
    std::cin.tie(nullptr);
    if (!query::serve(std::cin, std::cout, kernels.at(*kernel_name))) {
      // CLI11 exits quietly on RuntimeError, so the reason is told here.
      std::cerr << "nvis query: reading standard input or writing standard output failed: " << std::strerror(errno)
                << '\n';
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace nvis::cli
