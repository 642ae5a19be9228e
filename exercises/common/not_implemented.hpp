#pragma once
// What an exercise's skeleton throws until the student writes the function: every test of the
// exercise then fails, naming it (a skeleton returning zeros could pass the identity cases).

#include <stdexcept>
#include <string>

namespace exercise {

struct not_implemented : std::logic_error {
    explicit not_implemented(const std::string& function)
        : std::logic_error(function + " is not implemented yet: write it in the exercise's "
                                      "skeleton file (see the exercise's README.md)") {}
};

} // namespace exercise
