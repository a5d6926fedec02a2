# A C++ example shown in a page of docs/ must be the file in docs/examples that CI builds and
# runs, so the page cannot drift from code that compiles. -DPAGE=docs/x.md -DEXAMPLE=docs/examples/y.cpp
file(READ ${SOURCE_DIR}/${PAGE} page)
file(READ ${SOURCE_DIR}/${EXAMPLE} example)
string(FIND "${example}" "\n" first_newline)  # the file's first line is a comment for readers
math(EXPR body_start "${first_newline} + 1")
string(SUBSTRING "${example}" ${body_start} -1 example_body)
string(FIND "${page}" "```cpp\n${example_body}```" found)
if(found EQUAL -1)
  message(FATAL_ERROR "${PAGE} does not show ${EXAMPLE} (less its first line)")
endif()
