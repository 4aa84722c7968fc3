// semta: the command-line program. Every error becomes one line on stderr and
// an exit status here, and only here: 2 for bad input (scene, flag, file, no
// device), 1 for internal failures.
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "cli/commands.hpp"
#include "core/errors.hpp"

int main(int argc, char** argv) {
  CLI::App app{"semta: OpenCL radar simulation and processing engine (SEMTA)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "semta 0.1.0");
  semta::cli::Commands commands;
  commands.register_all(app);
  {
    std::string line = "semta";  // the command as typed, for provenance lines (semta calibrate)
    for (int i = 1; i < argc; ++i) line += std::string(" ") + argv[i];
    commands.set_command_line(line);
  }
  // `semta frob`: CLI11 would answer "A subcommand is required"; name it.
  if (argc > 1 && argv[1][0] != '-') {
    const std::string first = argv[1];
    std::string valid;
    bool known = false;
    for (const auto* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      known = known || sub->get_name() == first;
      valid += (valid.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "semta: unknown command '" << first.substr(0, 60) << "' (valid: " << valid << "; see semta --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
    return commands.run();
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "semta: " << e.what() << " (see semta --help)\n";
    return 2;
  } catch (const semta::Error& e) {
    std::cerr << "semta: " << e.what() << "\n";
    return e.exit_code();
  } catch (const std::exception& e) {
    std::cerr << "semta: internal error: " << e.what() << "\n";
    return 1;
  }
}
