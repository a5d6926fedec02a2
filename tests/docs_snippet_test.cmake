# The C++ example shown in docs/api.md must be the file docs/examples/pick_order.cpp that CI
# builds and runs, so the page cannot drift from code that compiles.
file(READ ${SOURCE_DIR}/docs/api.md page)
file(READ ${SOURCE_DIR}/docs/examples/pick_order.cpp example)
string(FIND "${example}" "\n" first_newline)  # the file's first line is a comment for readers
math(EXPR body_start "${first_newline} + 1")
string(SUBSTRING "${example}" ${body_start} -1 example_body)
string(FIND "${page}" "```cpp\n${example_body}```" found)
if(found EQUAL -1)
  message(FATAL_ERROR "docs/api.md does not show docs/examples/pick_order.cpp (less its first line)")
endif()
