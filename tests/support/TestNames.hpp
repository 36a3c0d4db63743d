#pragma once
// Names for the cases of parameterised suites (INSTANTIATE_TEST_SUITE_P's name generator): a case's own words
// with everything but letters and digits turned into '_', so that ctest and gtest print which case failed
// instead of a byte dump of the parameter.
#include <cctype>
#include <string>

namespace facet::test {

inline std::string caseName(std::string words) {
    for (char& c : words)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return words;
}

}  // namespace facet::test
