// Script mode: the annotation session driven by text, one command per line, for automation and
// tests; no display needed. docs/annotator.md lists the commands.
//
//   open ID                              go to image ID
//   next | prev                          the next or previous image
//   box CLASS XMIN YMIN XMAX YMAX        a new object (CLASS may hold spaces); prints its index
//   class INDEX CLASS                    set an object's class
//   move INDEX DX DY                     move a box by (DX, DY) pixels
//   resize INDEX XMIN YMIN XMAX YMAX     give a box new corners
//   delete INDEX                         remove an object and its relations
//   link CHILD PARENT                    CHILD rests on PARENT
//   unlink CHILD PARENT                  CHILD no longer rests on PARENT
//   verified yes|no                      mark the image verified or not
//   next-unverified                      the next image not marked verified
//   next-finding                         the next image with open findings (--review); prints
//                                        "ID: N open: CODE object K: MESSAGE; ..."
//   findings                             the current image's findings, open or resolved
//   proposals                            the current image's model proposals (--pred):
//                                        "K box CLASS SCORE XMIN YMIN XMAX YMAX",
//                                        "rN rel CHILD rests on PARENT SCORE"
//   accept K | accept rN                 accept a proposal (prints the new index, or
//                                        "CHILD rests on PARENT")
//   reject K | reject rN                 hide a proposal for the session
//   accept-all                           accept every shown proposal; prints what it did
//   next-disagreement                    the next image where the model disagrees with the
//                                        labels, worst first (--review-pred); prints
//                                        "ID: score X: MESSAGE; ..."
//   disagreements                        the current image's disagreements
//   difficult INDEX yes|no               set an object's <difficult>
//   truncated INDEX yes|no               set an object's <truncated>
//   duplicate INDEX                      a copy of an object, 10 px down and right; prints it
//   copy-prev                            the previous image's objects and their relations;
//                                        prints their new indices
//   add-class NAME                       append a class to the class list
//   undo | redo
//   save                                 write every modified annotation (and classes.txt);
//                                        the saved images are re-checked (--review)
//   export FILE.h5                       the saved dataset's training tensors (size 300)
//
// Blank lines and lines starting with '#' are skipped. The whole script is parsed before any
// command runs: a line that is not a command (unknown word, wrong number of arguments, a
// number that is not one) is a usage error, reported as `SCRIPT:LINE: why`, and nothing runs.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "vmrd/annotator/disagreements.hpp"
#include "vmrd/annotator/proposals.hpp"
#include "vmrd/annotator/review.hpp"
#include "vmrd/annotator/session.hpp"

namespace vmrd::annotator {

struct ScriptCommand {
  int line = 0;                 // 1-based line in the script
  std::string verb;             // "box", "link", ...
  std::string text;             // CLASS, NAME, ID, FILE, "yes"/"no"
  std::vector<double> numbers;  // the numeric arguments, in order
};

// Parses a script. Throws vmrd::ParseError(`name:line:column: why`) at the first bad line.
std::vector<ScriptCommand> parse_script(const std::string& text, const std::string& name);

struct ScriptOptions {
  bool keep_going = false;  // run the commands after a refused one (the exit status stays 1)
  // The review queue of next-finding and findings (refused without one); save re-checks it.
  ReviewQueue* review = nullptr;
  // The model proposals of proposals, accept, reject and accept-all (refused without them).
  Proposals* proposals = nullptr;
  // The ranking of next-disagreement and disagreements (refused without one).
  const DisagreementQueue* disagreements = nullptr;
};

// Runs the commands on `session`, after each one calling session.tick() (autosave). A refused
// command prints `SCRIPT:LINE: COMMAND: why` to `err`; without keep_going the commands after it
// are not run. `box` prints the new object's index on `out`. Returns 0 when every command ran,
// 1 when one was refused.
int run_script(Session& session, const std::vector<ScriptCommand>& commands,
               const std::string& name, const ScriptOptions& options, std::ostream& out,
               std::ostream& err);

}  // namespace vmrd::annotator
