// Numbers as the project writes them, in one place: annotation files, messages, reports and
// pictures all use these.
#pragma once

#include <cstddef>
#include <string>

namespace vmrd {

// A number as the writers write it: integral values as integers (38), others in the shortest
// form that reads back exactly (275.25).
std::string format_number(double v);

// At most `decimals` decimals, trailing zeros and a trailing point dropped, "-0" as "0"
// (format_decimals(0.1000004, 6) is "0.1"): stable text for files a simulator reads.
std::string format_decimals(double v, int decimals);

// One number by a printf pattern of one conversion ("%.1f", "%g"): report tables and labels.
std::string format_printf(const char* pattern, double v);

// The nearest integer, halves away from zero (std::lround), as an int: pixel positions.
int iround(double v);

// "1 image", "2 images": the count and the word for it.
std::string plural(std::size_t n, const char* one, const char* many);

}  // namespace vmrd
