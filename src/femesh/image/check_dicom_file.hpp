// A DICOM file checked byte by byte before GDCM reads it.
//
// Debian builds GDCM with its assert()s on, and GDCM allocates every length a
// file declares before it reads the bytes: what fuzz_dicom found (make fuzz,
// docs/security.md) ended the process or asked for gigabytes. So femesh walks
// the file first, the preamble, the file meta group and the data set,
// nested sequences and encapsulated pixel data included, and refuses what
// GDCM would trip on.
#pragma once

#include <string>

namespace femesh::detail {

// Throws InputError(file, reason) unless `file` is a DICOM file (Part 10,
// with its preamble) whose every element, sequence item and pixel-data
// fragment lies whole within the file and within what holds it.
void check_dicom_file(const std::string& file);

}  // namespace femesh::detail
