#include "vmrd/annotator/script.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <ostream>
#include <system_error>

#include "vmrd/error.hpp"
#include "vmrd/number.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd::annotator {

namespace {

struct Token {
  std::string text;
  int column = 0;  // 1-based
};

std::vector<Token> split_words(const std::string& line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return out;
}

// What each verb takes: how many numbers, and whether a text argument comes first (`text_first`:
// box's CLASS, which may hold spaces, comes before its four numbers; class's after its index).
enum class Text { none, before_numbers, after_numbers };
struct Syntax {
  int numbers;
  Text text;
  const char* usage;
};

const std::map<std::string, Syntax>& syntax() {
  static const std::map<std::string, Syntax> table = {
      {"open", {0, Text::after_numbers, "open ID"}},
      {"next", {0, Text::none, "next"}},
      {"prev", {0, Text::none, "prev"}},
      {"box", {4, Text::before_numbers, "box CLASS XMIN YMIN XMAX YMAX"}},
      {"class", {1, Text::after_numbers, "class INDEX CLASS"}},
      {"move", {3, Text::none, "move INDEX DX DY"}},
      {"resize", {5, Text::none, "resize INDEX XMIN YMIN XMAX YMAX"}},
      {"delete", {1, Text::none, "delete INDEX"}},
      {"link", {2, Text::none, "link CHILD PARENT"}},
      {"unlink", {2, Text::none, "unlink CHILD PARENT"}},
      {"verified", {0, Text::after_numbers, "verified yes|no"}},
      {"difficult", {1, Text::after_numbers, "difficult INDEX yes|no"}},
      {"truncated", {1, Text::after_numbers, "truncated INDEX yes|no"}},
      {"duplicate", {1, Text::none, "duplicate INDEX"}},
      {"copy-prev", {0, Text::none, "copy-prev"}},
      {"next-unverified", {0, Text::none, "next-unverified"}},
      {"next-finding", {0, Text::none, "next-finding"}},
      {"findings", {0, Text::none, "findings"}},
      {"proposals", {0, Text::none, "proposals"}},
      {"accept", {0, Text::after_numbers, "accept K"}},
      {"reject", {0, Text::after_numbers, "reject K"}},
      {"accept-all", {0, Text::none, "accept-all"}},
      {"next-disagreement", {0, Text::none, "next-disagreement"}},
      {"disagreements", {0, Text::none, "disagreements"}},
      {"add-class", {0, Text::after_numbers, "add-class NAME"}},
      {"undo", {0, Text::none, "undo"}},
      {"redo", {0, Text::none, "redo"}},
      {"save", {0, Text::none, "save"}},
      {"export", {0, Text::after_numbers, "export FILE.h5"}},
  };
  return table;
}

bool parse_number(const std::string& s, double& out) {
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;
  const auto [end, ec] = std::from_chars(first, last, out);
  return ec == std::errc() && end == last && std::isfinite(out);
}

// The verbs whose first number is an object index: it must be an integer.
bool takes_indices(const std::string& verb) {
  return verb == "class" || verb == "move" || verb == "resize" || verb == "delete" ||
         verb == "link" || verb == "unlink" || verb == "difficult" || verb == "truncated" ||
         verb == "duplicate";
}

int index_count(const std::string& verb) {
  if (verb == "link" || verb == "unlink") return 2;
  return takes_indices(verb) ? 1 : 0;
}

std::string rest_of_line(const std::string& line, const std::vector<Token>& words,
                         std::size_t from) {
  const std::size_t start = static_cast<std::size_t>(words[from].column - 1);
  const std::size_t end =
      static_cast<std::size_t>(words.back().column - 1) + words.back().text.size();
  return line.substr(start, end - start);
}

std::string command_text(const ScriptCommand& c) {
  std::string out = c.verb;
  if (c.verb == "box" && !c.text.empty()) out += " " + c.text;
  for (double v : c.numbers) out += " " + format_number(v);
  if (c.verb != "box" && !c.text.empty()) out += " " + c.text;
  return out;
}

// next-finding and findings: the review queue's (refused without one).
void review_command(Session& session, const std::string& verb, const ReviewQueue* review,
                    std::ostream& out) {
  if (!review) throw Refused("no review queue (vmrd annotate ROOT --review FINDINGS.json)");
  if (verb == "next-finding") {
    const std::optional<std::size_t> next = review->next_open(session);
    if (!next) {
      throw Refused("no image after " + session.current_id() + " has open findings (" +
                    std::to_string(review->open_count()) + " open, " +
                    std::to_string(review->resolved_count()) + " resolved)");
    }
    session.go_to(*next);
    out << open_findings_line(*review, session.current_id()) << "\n";
  } else {
    for (const std::string& line : findings_lines(*review, session.current_id())) {
      out << line << "\n";
    }
  }
}

// proposals, accept, reject, accept-all: the model proposals (refused without them).
void proposal_command(Session& session, const ScriptCommand& c, Proposals* proposals,
                      std::ostream& out) {
  if (!proposals) throw Refused("no model proposals (vmrd annotate ROOT --pred PRED.json)");
  if (c.verb == "proposals") {
    for (const std::string& line : proposals->lines(session)) out << line << "\n";
  } else if (c.verb == "accept") {
    out << proposals->accept(session, c.text) << "\n";
  } else if (c.verb == "reject") {
    proposals->reject(session, c.text);
  } else {
    for (const std::string& line : proposals->accept_all(session)) out << line << "\n";
  }
}

// next-disagreement and disagreements: the label-error ranking (refused without one).
void disagreement_command(Session& session, const std::string& verb, const DisagreementQueue* queue,
                          std::ostream& out) {
  if (!queue) {
    throw Refused("no disagreement ranking (vmrd annotate ROOT --review-pred PRED.json)");
  }
  if (verb == "next-disagreement") {
    const std::optional<std::size_t> next = queue->next(session);
    if (!next) {
      throw Refused("no image is ranked after " + session.current_id() + " (" +
                    std::to_string(queue->ranking().size()) + " ranked)");
    }
    session.go_to(*next);
    out << queue->summary_line(session) << "\n";
  } else {
    for (const std::string& line : queue->lines(session)) out << line << "\n";
  }
}

}  // namespace

std::vector<ScriptCommand> parse_script(const std::string& text, const std::string& name) {
  std::vector<ScriptCommand> commands;
  std::size_t begin = 0;
  int line_number = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ++line_number;
    begin = end + 1;
    const std::vector<Token> words = split_words(line);
    if (words.empty() || words[0].text[0] == '#') {
      if (end == text.size()) break;
      continue;
    }
    const auto fail = [&](int column, const std::string& why) {
      throw ParseError(name, line_number, column, why);
    };
    const std::string& verb = words[0].text;
    auto it = syntax().find(verb);
    if (it == syntax().end()) fail(words[0].column, "unknown command \"" + verb + "\"");
    const Syntax& sx = it->second;
    const int args = static_cast<int>(words.size()) - 1;
    const int needed = sx.numbers + (sx.text == Text::none ? 0 : 1);
    // A class name, an id or a path may hold spaces: the text is the rest of the line.
    const bool yes_or_no = verb == "verified" || verb == "difficult" || verb == "truncated";
    const bool proposal = verb == "accept" || verb == "reject";
    const bool text_may_hold_spaces = sx.text != Text::none && !yes_or_no && !proposal;
    if (args < needed || (args > needed && !text_may_hold_spaces)) {
      fail(words[0].column, "expected \"" + std::string(sx.usage) + "\"");
    }
    ScriptCommand c;
    c.line = line_number;
    c.verb = verb;
    // Numbers: box's are the last four words; the others' come right after the verb.
    const std::size_t first_number =
        sx.text == Text::before_numbers ? words.size() - static_cast<std::size_t>(sx.numbers) : 1;
    for (int k = 0; k < sx.numbers; ++k) {
      const Token& t = words[first_number + static_cast<std::size_t>(k)];
      double v = 0;
      if (!parse_number(t.text, v)) fail(t.column, "\"" + t.text + "\" is not a number");
      if (k < index_count(verb) && (v != std::floor(v) || std::fabs(v) > 2147483647.0)) {
        fail(t.column, "\"" + t.text + "\" is not an object index (a whole number)");
      }
      c.numbers.push_back(v);
    }
    if (sx.text == Text::before_numbers) {
      c.text = line.substr(static_cast<std::size_t>(words[1].column - 1),
                           static_cast<std::size_t>(words[first_number - 1].column - 1) +
                               words[first_number - 1].text.size() -
                               static_cast<std::size_t>(words[1].column - 1));
    } else if (sx.text == Text::after_numbers) {
      c.text = rest_of_line(line, words, 1 + static_cast<std::size_t>(sx.numbers));
    }
    if (yes_or_no && c.text != "yes" && c.text != "no") {
      fail(words.back().column, "expected \"" + std::string(sx.usage) + "\"");
    }
    if (proposal && !is_proposal_key(c.text)) {
      fail(words.back().column, "\"" + c.text +
                                    "\" is not a proposal: expected a box proposal's number "
                                    "(accept 3) or a relation proposal's (accept r1)");
    }
    commands.push_back(std::move(c));
    if (end == text.size()) break;
  }
  return commands;
}

int run_script(Session& session, const std::vector<ScriptCommand>& commands,
               const std::string& name, const ScriptOptions& options, std::ostream& out,
               std::ostream& err) {
  int status = 0;
  for (const ScriptCommand& c : commands) {
    const auto& n = c.numbers;
    const auto index = [&](std::size_t k) { return static_cast<int>(n[k]); };
    try {
      if (c.verb == "open") {
        session.go_to(c.text);
      } else if (c.verb == "next") {
        session.next();
      } else if (c.verb == "prev") {
        session.prev();
      } else if (c.verb == "box") {
        out << session.add_box(c.text, Box{n[0], n[1], n[2], n[3]}) << "\n";
      } else if (c.verb == "class") {
        session.set_class(index(0), c.text);
      } else if (c.verb == "move") {
        session.move(index(0), n[1], n[2]);
      } else if (c.verb == "resize") {
        session.resize(index(0), Box{n[1], n[2], n[3], n[4]});
      } else if (c.verb == "delete") {
        session.remove(index(0));
      } else if (c.verb == "link") {
        session.link(index(0), index(1));
      } else if (c.verb == "unlink") {
        session.unlink(index(0), index(1));
      } else if (c.verb == "verified") {
        session.set_verified(c.text == "yes");
      } else if (c.verb == "difficult") {
        session.set_difficult(index(0), c.text == "yes");
      } else if (c.verb == "truncated") {
        session.set_truncated(index(0), c.text == "yes");
      } else if (c.verb == "duplicate") {
        out << session.duplicate(index(0)) << "\n";
      } else if (c.verb == "copy-prev") {
        const std::vector<int> added = session.copy_previous();
        for (std::size_t k = 0; k < added.size(); ++k) out << (k ? " " : "") << added[k];
        out << "\n";
      } else if (c.verb == "next-unverified") {
        const std::optional<std::size_t> next = session.next_unverified();
        if (!next) throw Refused("no image after " + session.current_id() + " is unverified");
        session.go_to(*next);
      } else if (c.verb == "next-finding" || c.verb == "findings") {
        review_command(session, c.verb, options.review, out);
      } else if (c.verb == "proposals" || c.verb == "accept" || c.verb == "reject" ||
                 c.verb == "accept-all") {
        proposal_command(session, c, options.proposals, out);
      } else if (c.verb == "next-disagreement" || c.verb == "disagreements") {
        disagreement_command(session, c.verb, options.disagreements, out);
      } else if (c.verb == "add-class") {
        session.add_class(c.text);
      } else if (c.verb == "undo") {
        session.undo();
      } else if (c.verb == "redo") {
        session.redo();
      } else if (c.verb == "save") {
        save_and_recheck(session, options.review);
      } else if (c.verb == "export") {
        session.export_tensors(c.text);
      }
      session.tick();
    } catch (const Refused& e) {
      err << name << ":" << c.line << ": " << command_text(c) << ": " << e.what() << "\n";
      status = 1;
      if (!options.keep_going) break;
    }
  }
  out.flush();
  return status;
}

}  // namespace vmrd::annotator
