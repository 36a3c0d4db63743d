#pragma once
// Errors carried by value. Loading and parsing return Expected<T>; nothing throws across the frame loop.
// An Error names the file, the field (a JSON pointer, a glTF path or a CLI option) and what was wrong.
#include <expected>
#include <string>
#include <utility>

namespace facet::core {

struct Error {
    std::string file;     // file the error is about; empty when none
    std::string field;    // path inside the file, e.g. "/entities/3/components/Light/intensity"; may be empty
    std::string message;  // what was expected and what was found

    // "file: field: message", leaving out the parts that are empty.
    std::string toString() const;
};

template <class T>
using Expected = std::expected<T, Error>;

inline std::unexpected<Error> fail(std::string file, std::string field, std::string message) {
    return std::unexpected<Error>(Error{std::move(file), std::move(field), std::move(message)});
}

}  // namespace facet::core
