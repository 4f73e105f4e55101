// tmprl: task-motion planning with reinforcement learning, with physics in the loop.
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "tmprl/check.hpp"
#include "tmprl/learning/build_info.hpp"
#include "tmprl/learning/results_folder.hpp"
#include "tmprl/suggest.hpp"
#include "tmprl/world/diagnostics.hpp"

void tmprl::cli::ensureParentFolder(const std::string& file) {
  const std::filesystem::path parent = std::filesystem::path(file).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec)
    throw ExitError(1, "cannot create the folder " + parent.string() + " for " + file + ": " + ec.message());
}

std::string tmprl::cli::dataDirectory() {
  const char* env = std::getenv("TMPRL_DATA_DIR");
  return env ? env : TMPRL_SOURCE_DATA_DIR;
}

namespace {

// `tmprl --version`: this build and the libraries it runs with.
std::string versionText() {
  std::string text;
  for (const auto& [name, value] : tmprl::learning::buildInfo()) text += name + " " + value + "\n";
  text.pop_back();
  return text;
}

constexpr const char* kExitCodes = R"(Exit codes:
  0    success
  1    internal error (a bug of tmprl's), or the environment failed: an output that cannot be
       written, a helper program (python3, sbatch) that fails
  2    bad input or usage: a broken world or config, an unknown name, a bad option, a results
       folder that holds other results
  3    the command ran but found no success: navigate did not reach its goal; plan found no
       plan that beats the bound, or its solver failed
  130  interrupted (SIGINT or SIGTERM): what is finished is kept; rerun with --resume
)";

// A typo in a command or an option names what was meant: "unknown command 'navigat'; did you
// mean 'navigate'?". Empty when the parse error is of another kind.
std::string typoHint(CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
  const bool no_command = app.get_subcommands().empty();
  if (no_command && dynamic_cast<const CLI::RequiredError*>(&e) && argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> commands;
    for (const CLI::App* sub : app.get_subcommands({})) commands.push_back(sub->get_name());
    return tmprl::unknownName("command", argv[1], commands, 20);
  }
  if (!dynamic_cast<const CLI::ExtrasError*>(&e)) return "";
  CLI::App* command = no_command ? &app : app.get_subcommands().back();
  std::vector<std::string> options;
  for (const CLI::Option* o : command->get_options())
    for (const std::string& name : o->get_lnames()) options.push_back("--" + name);
  std::string hint;
  for (const std::string& arg : command->remaining())
    if (arg.size() > 1 && arg[0] == '-') {
      const std::string typed = arg.substr(0, arg.find('='));
      hint += (hint.empty() ? "" : "\n") + tmprl::unknownName("option", typed, options, 0);
    }
  return hint;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tmprl: task-motion planning with reinforcement learning, physics in the loop"};
  app.require_subcommand(1);
  app.set_version_flag("--version", versionText,
                       "Print the version, the git revision and the libraries' versions");
  app.footer(kExitCodes);
  tmprl::cli::addCheckCommand(app);
  tmprl::cli::addPlanCommand(app);
  tmprl::cli::addNavigateCommand(app);
  tmprl::cli::addExperimentCommands(app);
  tmprl::cli::addRenderCommand(app);
  tmprl::cli::addReproduceCommand(app);
  tmprl::cli::addImportRosCommand(app);
  tmprl::cli::addReplayCommand(app);
  tmprl::cli::addSlurmCommand(app);
  tmprl::cli::addDeployCommand(app);
  tmprl::cli::addBenchCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; any other parse error is bad usage.
    if (const std::string hint = typoHint(app, e, argc, argv); !hint.empty()) {
      std::cerr << "tmprl: " << hint << "\nRun with --help for more information.\n";
      return 2;
    }
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const tmprl::world::LoadError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  } catch (const tmprl::learning::ResultsExist& e) {
    std::cerr << "tmprl: " << e.what() << '\n';
    return 2;
  } catch (const tmprl::cli::ExitError& e) {
    if (*e.what()) std::cerr << "tmprl: " << e.what() << '\n';
    return e.code;
  } catch (const tmprl::InternalError& e) {
    // A bug of tmprl's own, not of the input: say so, so that it gets reported.
    std::cerr << "tmprl: " << e.what() << " (a bug in tmprl; please report it with the command that ran)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "tmprl: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
