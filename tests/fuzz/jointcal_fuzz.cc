// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// The readers' mutation fuzzer (docs/testing.md "Sanitizers and fuzzing"):
//   jointcal_fuzz TARGET (--seconds S | --inputs N) --seed K [--regressions DIR]   mutants of the target's seeds
//   jointcal_fuzz TARGET --replay FILE|DIR...                        the given inputs, once each
// Each input is written to a temporary file and read in-process. An InputError with a one-line
// message naming the file is the expected outcome of bad input; a finding is any other exception,
// a crash or sanitizer report, an input running over 5 s, a NaN or inf (or inconsistent sizes) in a
// result the reader accepted, or a message that is not one line naming the file. The first finding
// is written to DIR/TARGET/NAME.input (DIR: tests/fuzz/regressions) and the run stops, status 1.
#include "forward/ParameterFile.h"
#include "tests/fuzz/FuzzTargets.h"
#include "tests/fuzz/Mutator.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/common_interface_defs.h>
#endif

namespace fs = std::filesystem;
using namespace jointcal;

namespace
{
  constexpr unsigned int time_limit_s = 5;

  // What a signal handler or the sanitizer's death callback needs, set before each input runs.
  const std::string *current_input = nullptr;
  char crash_file[4096] = "";  // where the input goes when the process dies with it
  char hang_file[4096] = "";

  void write_all(int fd, const char *data, std::size_t size)
  {
    while (size > 0)
      {
        const ssize_t n = ::write(fd, data, size);
        if (n <= 0)
          return;
        data += n;
        size -= std::size_t(n);
      }
  }

  void say(const char *text) { write_all(2, text, std::strlen(text)); }

  // Async-signal-safe: the input as it stands, to file.
  void save_current(const char *file)
  {
    if (current_input == nullptr || file[0] == '\0')
      return;
    const int fd = ::open(file, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0)
      return;
    write_all(fd, current_input->data(), current_input->size());
    ::close(fd);
    say("jointcal_fuzz: input written to ");
    say(file);
    say("\n");
  }

  void on_hang(int)
  {
    say("jointcal_fuzz: finding: the input runs over the time limit\n");
    save_current(hang_file);
    ::_exit(1);
  }

  void on_crash(int sig)
  {
    say("jointcal_fuzz: finding: the reader crashed (signal)\n");
    save_current(crash_file);
    ::signal(sig, SIG_DFL);
    ::raise(sig);
  }

  // A segmentation fault (a stack overflow among them, hence the alternate stack): the input is
  // saved, then the handler installed before (the sanitizer's report) or the default action runs.
  struct sigaction previous_segv;
  void on_segv(int sig, siginfo_t *info, void *context)
  {
    say("jointcal_fuzz: finding: the reader crashed (segmentation fault)\n");
    save_current(crash_file);
    current_input = nullptr;
    if ((previous_segv.sa_flags & SA_SIGINFO) && previous_segv.sa_sigaction != nullptr)
      previous_segv.sa_sigaction(sig, info, context);
    ::signal(sig, SIG_DFL);
    ::raise(sig);
  }

#if defined(__SANITIZE_ADDRESS__)
  void on_sanitizer_death()
  {
    say("jointcal_fuzz: finding: sanitizer report\n");
    save_current(crash_file);
  }
#endif

  void install_handlers()
  {
    ::signal(SIGALRM, on_hang);
    ::signal(SIGABRT, on_crash);
#if defined(__SANITIZE_ADDRESS__)
    __sanitizer_set_death_callback(on_sanitizer_death);
#else
    ::signal(SIGBUS, on_crash);
    ::signal(SIGFPE, on_crash);
#endif
    static std::vector<char> alternate_stack(1 << 20);
    stack_t st{};
    st.ss_sp = alternate_stack.data();
    st.ss_size = alternate_stack.size();
    ::sigaltstack(&st, nullptr);
    struct sigaction sa{};
    sa.sa_sigaction = on_segv;
    sa.sa_flags = SA_SIGINFO | SA_ONSTACK;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGSEGV, &sa, &previous_segv);
  }

  std::string first_line(const std::string &s)
  {
    return s.substr(0, s.find('\n'));
  }

  // A multi-line message (deal.II's) with its lines joined and blanks squeezed.
  std::string one_line(const std::string &s)
  {
    std::string out;
    for (const char c : s)
      if (c == '\n' || c == ' ' || c == '\t' || c == '-')
        {
          if (!out.empty() && out.back() != ' ')
            out += ' ';
        }
      else
        out += c;
    return out;
  }

  std::string shortened(const std::string &s)
  {
    return s.size() <= 400 ? s : s.substr(0, 400) + "... (" + std::to_string(s.size()) + " characters)";
  }

  std::string read_bytes(const std::string &file)
  {
    std::ifstream in(file, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }

  enum class Outcome
  {
    accepted,
    rejected, // InputError, as expected
    finding
  };

  struct Runner
  {
    const FuzzTarget &target;
    std::string input_file; // the temporary file the reader is given
    std::string finding;    // what went wrong, when the outcome is a finding
    std::string message;    // the InputError's, when the input is rejected

    // Runs one input; crash_name and hang_name: where the input goes if the process dies on it.
    Outcome run(const std::string &input, const std::string &crash_name, const std::string &hang_name)
    {
      {
        std::ofstream out(input_file, std::ios::binary | std::ios::trunc);
        out.write(input.data(), std::streamsize(input.size()));
      }
      current_input = &input;
      std::snprintf(crash_file, sizeof crash_file, "%s", crash_name.c_str());
      std::snprintf(hang_file, sizeof hang_file, "%s", hang_name.c_str());
      ::alarm(time_limit_s);
      Outcome outcome = Outcome::finding;
      try
        {
          finding = target.read(input_file);
          outcome = finding.empty() ? Outcome::accepted : Outcome::finding;
          if (!finding.empty())
            finding = "accepted with " + finding;
        }
      catch (const InputError &e)
        {
          message = e.what();
          finding = message_problem(message, input_file);
          if (finding.empty())
            outcome = Outcome::rejected;
          else
            finding += ": " + std::string(e.what());
        }
      catch (const dealii::ExceptionBase &e)
        {
          finding = "deal.II exception: " + one_line(e.what());
        }
      catch (const nlohmann::json::exception &e)
        {
          finding = "nlohmann::json exception: " + std::string(e.what());
        }
      catch (const std::exception &e)
        {
          finding = "exception (not InputError): " + first_line(e.what());
        }
      catch (...)
        {
          finding = "an exception of unknown type";
        }
      ::alarm(0);
      current_input = nullptr;
      return outcome;
    }
  };

  int usage()
  {
    std::cerr << "usage: jointcal_fuzz TARGET (--seconds S | --inputs N) --seed K [--regressions DIR]\n"
                 "       jointcal_fuzz TARGET --replay FILE|DIR...\n"
                 "targets:";
    for (const auto &t : fuzz_targets(JOINTCAL_SOURCE_DIR))
      std::cerr << " " << t.name;
    std::cerr << "\n";
    return 2;
  }

  int replay(Runner &runner, const std::vector<std::string> &paths)
  {
    std::vector<std::string> files;
    for (const auto &p : paths)
      if (fs::is_directory(p))
        {
          std::vector<std::string> in_dir;
          for (const auto &e : fs::directory_iterator(p))
            if (e.is_regular_file())
              in_dir.push_back(e.path().string());
          std::sort(in_dir.begin(), in_dir.end());
          files.insert(files.end(), in_dir.begin(), in_dir.end());
        }
      else if (fs::exists(p))
        files.push_back(p);
      else
        std::cout << p << ": no such file or directory (nothing to replay)\n";
    int failed = 0;
    for (const auto &f : files)
      {
        const Outcome o = runner.run(read_bytes(f), "", "");
        std::cout << f << ": "
                  << (o == Outcome::accepted   ? "accepted"
                      : o == Outcome::rejected ? "rejected: " + shortened(runner.message)
                                               : "FINDING: " + shortened(runner.finding))
                  << std::endl;
        failed += o == Outcome::finding;
      }
    std::cout << runner.target.name << ": " << files.size() << " inputs replayed, " << failed << " findings" << std::endl;
    return failed == 0 ? 0 : 1;
  }

  // For `seconds`, or for `inputs` inputs when that is not 0 (the same inputs on any machine).
  int fuzz(Runner &runner, double seconds, std::size_t inputs, std::uint64_t seed, const std::string &regressions)
  {
    const std::vector<std::string> seeds = runner.target.seeds();
    if (seeds.empty())
      {
        std::cerr << runner.target.name << ": no seeds\n";
        return 2;
      }
    const std::string dir = regressions + "/" + runner.target.name;
    fs::create_directories(dir);
    Mutator mutator(seed);
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&]() { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    std::size_t n = 0, accepted = 0, rejected = 0;
    double next_report = 30;
    while (n < seeds.size() || (inputs > 0 ? n < inputs : elapsed() < seconds))
      {
        // The seeds first as they are, then mutants of them.
        const std::string input = n < seeds.size() ? seeds[n] : mutator.mutate(seeds[mutator.below(seeds.size())], seeds);
        const std::string name = dir + "/seed" + std::to_string(seed) + "-input" + std::to_string(n);
        const Outcome o = runner.run(input, name + "-crash.input", name + "-hang.input");
        ++n;
        if (o == Outcome::finding)
          {
            const std::string file = name + ".input";
            std::ofstream(file, std::ios::binary).write(input.data(), std::streamsize(input.size()));
            std::cout << runner.target.name << ": finding at input " << n - 1 << " (seed " << seed
                      << "): " << shortened(runner.finding) << "\ninput written to " << file << std::endl;
            return 1;
          }
        (o == Outcome::accepted ? accepted : rejected) += 1;
        if (elapsed() >= next_report)
          {
            std::cout << runner.target.name << ": " << n << " inputs in " << int(elapsed()) << " s" << std::endl;
            next_report += 30;
          }
      }
    std::cout << runner.target.name << ": " << n << " inputs in " << elapsed() << " s (seed " << seed << ", "
              << seeds.size() << " seeds): " << accepted << " accepted, " << rejected
              << " rejected with an InputError, no finding" << std::endl;
    return 0;
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h")
    return usage();
  const std::vector<FuzzTarget> targets = fuzz_targets(JOINTCAL_SOURCE_DIR);
  const auto target = std::find_if(targets.begin(), targets.end(), [&](const FuzzTarget &t) { return t.name == args[0]; });
  if (target == targets.end())
    {
      std::cerr << "jointcal_fuzz: unknown target '" << args[0] << "'\n";
      return usage();
    }
  double seconds = 10;
  std::size_t inputs = 0;
  bool timed = false; // --seconds given
  std::uint64_t seed = 1;
  std::string regressions = JOINTCAL_FUZZ_REGRESSIONS;
  std::vector<std::string> replay_files;
  bool replaying = false;
  try
    {
      for (std::size_t i = 1; i < args.size(); ++i)
        {
          if (args[i] == "--replay")
            replaying = true;
          else if (replaying)
            replay_files.push_back(args[i]);
          else if (args[i] == "--seconds" && i + 1 < args.size())
            seconds = std::stod(args[++i]), timed = true;
          else if (args[i] == "--inputs" && i + 1 < args.size())
            inputs = std::stoull(args[++i]);
          else if (args[i] == "--seed" && i + 1 < args.size())
            seed = std::stoull(args[++i]);
          else if (args[i] == "--regressions" && i + 1 < args.size())
            regressions = args[++i];
          else
            return usage();
        }
    }
  catch (const std::exception &)
    {
      return usage();
    }
  if (timed && inputs > 0)
    return usage(); // one stopping rule

  char tmp[] = "/tmp/jointcal-fuzz-XXXXXX";
  if (::mkdtemp(tmp) == nullptr)
    {
      std::cerr << "jointcal_fuzz: cannot make a temporary directory\n";
      return 2;
    }
  Runner runner{*target, std::string(tmp) + "/input" + target->extension, "", ""};
  install_handlers();
  const int status = replaying ? replay(runner, replay_files) : fuzz(runner, seconds, inputs, seed, regressions);
  std::error_code ignored;
  fs::remove_all(tmp, ignored);
  return status;
}
