// Writing outputs: in place of a regular file only, with its mode kept, never over an input, all
// files of one output or none, and no temporary file left by a signal that a handler can catch.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aip::support {

/// One file of an output: where it goes and all of its contents.
struct OutputFile {
  std::string path;
  std::string_view contents;
};

/// Why an output was not written: the file it is about and the reason.
struct WriteFailure {
  std::string path;
  std::string reason;
};

/// Checks that `path` may be written: a new name in an existing folder, an existing regular file,
/// or a symbolic link to one (followed: the file it names is replaced, the link is kept). Refused,
/// with the reason: a directory, device, FIFO or socket (replacing it would change what it is);
/// a link to nothing; the same file as one of `inputs` (compared by device and inode, so another
/// name of an input is caught too). Returns the path to write to, with links resolved.
[[nodiscard]] std::optional<std::string> output_target(const std::string& path, const std::vector<std::string>& inputs,
                                                       std::string& reason);

/// Writes every file of `files`, or none: each goes to a temporary file beside its target, with
/// an unpredictable name and the target's mode (a new file: the mode the umask gives it), is
/// flushed, and only when all are complete are they renamed into place. A rename that fails puts
/// the files renamed before it back as they were. Every target is first checked by
/// `output_target`. While a temporary file exists it is known to `remove_temporary_files`.
/// Safe to call from several threads (no umask() is involved).
[[nodiscard]] std::optional<WriteFailure> write_files_atomically(const std::vector<OutputFile>& files,
                                                                 const std::vector<std::string>& inputs = {});

/// One file: `write_files_atomically({{path, contents}}, inputs)`, the reason on failure.
[[nodiscard]] std::optional<std::string> write_file_atomically(const std::string& path, std::string_view contents,
                                                               const std::vector<std::string>& inputs = {});

/// Creates an empty temporary file beside `target` (in its folder, `.NAME.tmp-` and 16 random
/// characters, created exclusively with `mode` less the umask) and registers it for
/// `remove_temporary_files`. Returns its descriptor, with its name and slot; -1 and the reason
/// on failure.
int open_temporary_beside(const std::string& target, unsigned mode, std::string& temporary, int& slot,
                          std::string& reason);

/// Registers a temporary file made elsewhere (a child's output) so that `remove_temporary_files`
/// removes it; returns a slot for `forget_temporary_file`, or -1 when every slot is taken.
int remember_temporary_file(const std::string& path);
void forget_temporary_file(int slot);

/// Removes every temporary file of a write in progress. Async-signal-safe: meant for a SIGINT or
/// SIGTERM handler of the program, which then ends. (SIGKILL cannot be caught: a file can remain.)
void remove_temporary_files() noexcept;

}  // namespace aip::support
