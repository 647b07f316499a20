// A file that cannot be used as a recording: it names the file and what is wrong with it.
#pragma once

#include "atc/common/input_error.hpp"

namespace atc::recording {

/// Not a recording this build reads (no such file, not SQLite, another format version, a table or
/// column missing, a row whose value does not fit its field), or a recording that cannot be
/// created (the file exists, its directory is not writable). Programs exit 2 on it.
class RecordingError : public common::InputError {
 public:
  using common::InputError::InputError;
};

}  // namespace atc::recording
