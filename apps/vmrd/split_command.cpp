// vmrd split: two split lists, deterministic for a seed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/image_sets.hpp"
#include "vmrd/split.hpp"

namespace vmrd::app {

namespace {

namespace fs = std::filesystem;

const char* const kPlainName =
    "letters, digits, _, - and .; not starting with ., without .., at most 200 characters";

// A split name that is a plain file name everywhere: letters, digits, _, - and ., not starting
// with . (no hidden file, no . or ..), without .. and at most 200 characters (a file name of
// 204 bytes fits every file system).
bool plain_name(const std::string& name) {
  if (name.empty() || name.size() > 200 || name.front() == '.') return false;
  if (name.find("..") != std::string::npos) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}

std::string lower(std::string s) {
  for (char& c : s) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return s;
}

// %g, then nudged (at the sixth significant digit) until `works` holds of the value shown.
std::string shown_where(double v, double step, const std::function<bool(double)>& works) {
  for (int tries = 0; tries < 8; ++tries) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    if (works(cli::parse_number(buffer).value_or(v))) return buffer;
    v += step * std::fabs(v) * 1e-6;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// Whether `f` is the file `a` or `b` names (by name, or the same file under another name).
bool is_one_of(const fs::path& f, const fs::path& a, const fs::path& b) {
  for (const fs::path& p : {a, b}) {
    std::error_code ec;
    if (f.filename() == p.filename() || fs::equivalent(f, p, ec)) return true;
  }
  return false;
}

// "a", "a and b", "a, b and c".
std::string listed(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (k > 0) out += k + 1 == items.size() ? " and " : ", ";
    out += items[k];
  }
  return out;
}

// The two names of --names (FIRST,SECOND), checked; nothing (the error written to `err`) when
// they are not two different plain names.
std::optional<std::pair<std::string, std::string>> split_names(const std::string& names,
                                                               std::ostream& err) {
  const std::string hint = "\nRun 'vmrd split --help' for usage.\n";
  const auto comma = names.find(',');
  if (comma == std::string::npos || comma == 0 || comma + 1 == names.size() ||
      names.find(',', comma + 1) != std::string::npos) {
    err << "vmrd split: --names takes two names, like trainval,test" << hint;
    return std::nullopt;
  }
  const std::string train_name = names.substr(0, comma), test_name = names.substr(comma + 1);
  for (const std::string& name : {train_name, test_name}) {
    if (!plain_name(name)) {
      err << "vmrd split: --names: '" << name << "' is not a plain name (" << kPlainName << ")"
          << hint;
      return std::nullopt;
    }
  }
  if (lower(train_name) == lower(test_name)) {
    err << "vmrd split: --names needs two different names, not '" << train_name << "' and '"
        << test_name << "'"
        << (train_name == test_name ? "" : " (one file where letter case does not count)") << hint;
    return std::nullopt;
  }
  return std::pair{train_name, test_name};
}

// Whether the dataset's size allows the test ratio a split (neither side empty); when not, says
// why, with the ratios that would, to `err`.
bool ratio_fits(const SplitCommand& cmd, std::size_t images, const std::string& train_name,
                const std::string& test_name, std::ostream& err) {
  if (images == 0) {
    err << "vmrd split: " << cmd.root.string() << ": no annotations to split ("
        << (cmd.root / "Annotations").string() << " has no .xml files)\n";
    return false;
  }
  if (images == 1) {
    err << "vmrd split: " << cmd.root.string()
        << " has 1 image; two splits need at least 2 (one in each)\n";
    return false;
  }
  const std::size_t test_size = test_split_size(cmd.test_ratio, images);
  if (test_size != 0 && test_size != images) return true;
  // The ratios that leave neither split empty: round(ratio x images) in [1, images - 1], shown
  // so that every ratio in the range shown works.
  const auto works = [&](double r) {
    const std::size_t t = test_split_size(r, images);
    return t >= 1 && t + 1 <= images;
  };
  const double n = double(images);
  const std::string lo = shown_where(0.5 / n, 1, works);
  const std::string hi =
      shown_where((n - 0.5) / n, -1, [&](double r) { return works(std::nextafter(r, 0.0)); });
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%g", cmd.test_ratio);
  err << "vmrd split: --test-ratio " << ratio << " gives " << test_name << " " << test_size
      << " of " << images << " images and " << train_name << " " << images - test_size << "; with "
      << images << " images, a ratio in [" << lo << ", " << hi << ") leaves neither empty\n";
  return false;
}

// The split options the command's flags give.
SplitOptions split_options(const SplitCommand& cmd) {
  SplitOptions options;
  options.test_ratio = cmd.test_ratio;
  options.seed = cmd.seed;
  options.stratify = cmd.stratify == "none"      ? Stratify::none
                     : cmd.stratify == "classes" ? Stratify::classes
                                                 : Stratify::objects;
  options.group = cmd.group;
  return options;
}

// The lists in `list_dir` now (regular *.txt files, as validate and load_dataset read them) that
// are not the two to write, sorted; nothing (the reasons written to `err`) when one of the two
// is not a file, the folder cannot be listed, or (without --force) a list is there.
std::optional<std::vector<fs::path>> other_lists(const fs::path& list_dir,
                                                 const fs::path& train_file,
                                                 const fs::path& test_file, bool force,
                                                 std::ostream& err) {
  for (const fs::path& f : {train_file, test_file}) {
    std::error_code ec;
    const fs::file_status st = fs::status(f, ec);
    if (fs::exists(st) && !fs::is_regular_file(st)) {
      err << f.string() << ": not a file; cannot write the list there\n";
      return std::nullopt;
    }
  }
  std::vector<fs::path> others;
  bool refused = false;
  std::error_code ec;
  std::vector<fs::path> present;
  if (fs::is_directory(list_dir, ec)) {
    for (fs::directory_iterator it(list_dir, ec), end; !ec && it != end; it.increment(ec)) {
      std::error_code file_ec;
      if (it->path().extension() == ".txt" && it->is_regular_file(file_ec)) {
        present.push_back(it->path());
      }
    }
    if (ec) {
      err << list_dir.string() << ": cannot list: " << ec.message() << "\n";
      return std::nullopt;
    }
  }
  std::sort(present.begin(), present.end());
  for (const fs::path& f : present) {
    const bool ours = is_one_of(f, train_file, test_file);
    if (!ours) others.push_back(f);
    if (force) continue;
    refused = true;
    if (ours) {
      err << f.string() << ": exists (use --force to replace the split files)\n";
    } else {
      err << f.string()
          << ": a list of another split; its ids would overlap the new lists (use --force "
             "to remove it)\n";
    }
  }
  if (refused) return std::nullopt;
  return others;
}

// Removes the lists of other splits (not those just written), saying which; kExitUsage when one
// cannot be removed.
int remove_other_lists(const std::vector<fs::path>& others, const fs::path& train_file,
                       const fs::path& test_file, std::ostream& out, std::ostream& err) {
  std::vector<std::string> removed;
  int status = kExitOk;
  for (const fs::path& f : others) {
    // On a file system where letter case does not count, Test.txt is the test.txt just written.
    if (is_one_of(f, train_file, test_file)) continue;
    std::error_code ec;
    if (fs::remove(f, ec)) {
      removed.push_back(f.string());
    } else if (ec) {
      err << f.string() << ": cannot remove: " << ec.message()
          << " (a list of another split; validate will find its ids in the new lists too)\n";
      status = kExitUsage;
    }
  }
  if (!removed.empty()) {
    out << "removed " << listed(removed)
        << (removed.size() == 1 ? " (a list of another split)\n" : " (lists of another split)\n");
  }
  return status;
}

}  // namespace

int run_split(const SplitCommand& cmd, std::ostream& out, std::ostream& err) {
  const auto names = split_names(cmd.names, err);
  if (!names) return kExitUsage;
  const std::string train_name = names->first, test_name = names->second;
  return guarded(err, [&] {
    const Dataset ds = load_with_progress(cmd.root, "", 0);
    if (!ratio_fits(cmd, ds.ids.size(), train_name, test_name, err)) return kExitUsage;
    SplitResult r;
    try {
      r = make_split(ds, split_options(cmd));
    } catch (const std::invalid_argument& e) {
      err << "vmrd split: " << e.what() << "\n";
      return kExitUsage;
    }

    // The lists there now: the two to write (replaced with --force) and those of other names
    // (removed with --force: a split covers every image, so their ids would overlap the new
    // lists).
    const fs::path list_dir = image_set_path(cmd.root, train_name).parent_path();
    const fs::path train_file = image_set_path(cmd.root, train_name);
    const fs::path test_file = image_set_path(cmd.root, test_name);
    const auto others = other_lists(list_dir, train_file, test_file, cmd.force, err);
    if (!others) return kExitUsage;

    out << format_split_summary(ds, r, train_name, test_name);
    fs::create_directories(list_dir);
    write_image_set(train_file, r.train);
    write_image_set(test_file, r.test);
    out << "wrote " << train_file.string() << " and " << test_file.string() << "\n";
    // The new lists are in place before the old ones go: a crash between leaves both, never
    // neither, and a second run with --force finishes the job.
    return remove_other_lists(*others, train_file, test_file, out, err);
  });
}

CLI::App* add_split_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<SplitCommand>();
  CLI::App* sub = app.add_subcommand("split", "Write two split lists, deterministic for a seed");
  sub->add_option("ROOT", cmd->root, "Dataset folder")->required();
  sub->add_option("--test-ratio", cmd->test_ratio,
                  "Share of images in the second split; each split must get at least one")
      ->required()
      ->check(cli::number_between(0, 1));
  sub->add_option("--seed", cmd->seed, "Random seed: equal seeds give identical lists")
      ->required()
      ->check(cli::seed_number());
  sub->add_option("--stratify", cmd->stratify, "objects (default), classes or none")
      ->check(CLI::IsMember({"objects", "classes", "none"}));
  sub->add_option("--group", cmd->group,
                  "Regex; ids sharing its first capture group stay in one split");
  sub->add_option(
      "--names", cmd->names,
      std::string("The two split names, FIRST,SECOND (default trainval,test): ") + kPlainName);
  sub->add_flag("--force", cmd->force,
                "Replace the two lists, and remove split lists of other names");
  run = [cmd] { return run_split(*cmd, std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrd::app
