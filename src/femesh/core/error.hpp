// The one error type of femesh's library: bad input from the user.
//
// Every reader, option check and edit throws InputError, naming where the
// problem is (a file, a field, an item) and what is wrong. The library never
// prints or exits; the CLI (and later the server) catch it once at the edge and
// turn it into a one-line message and an exit status (or an HTTP 400).
#pragma once

#include <stdexcept>
#include <string>

namespace femesh {

class InputError : public std::runtime_error {
 public:
  // where: a file path, an option ("--divisions") or an item ("block 3").
  // what: the reason, phrased so that "where: what" reads as one sentence.
  InputError(std::string where, std::string what)
      : std::runtime_error(where.empty() ? what : where + ": " + what),
        where_(std::move(where)),
        what_(std::move(what)) {}

  const std::string& where() const noexcept { return where_; }
  const std::string& reason() const noexcept { return what_; }

 private:
  std::string where_;
  std::string what_;
};

}  // namespace femesh
