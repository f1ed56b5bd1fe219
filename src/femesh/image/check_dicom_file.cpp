// See check_dicom_file.hpp. Each check names what fuzz_dicom found GDCM doing
// without it.
#include "femesh/image/check_dicom_file.hpp"

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>

#include "femesh/core/error.hpp"

namespace femesh::detail {
namespace {

constexpr std::uint64_t kUndefinedLength = 0xffffffffu;
// Deeper nesting than any real file holds; the walk recurses per level.
constexpr int kMaxDepth = 32;

// The dictionary VR of the elements GDCM's ImageHelper reads for an image's
// geometry and pixel format, or nullptr for any other element.
const char* image_element_vr(unsigned group, unsigned element) {
  struct Entry {
    unsigned group, element;
    const char* vr;
  };
  static constexpr Entry kEntries[] = {
      {0x0018, 0x0050, "DS"}, {0x0018, 0x0088, "DS"}, {0x0020, 0x0032, "DS"},
      {0x0020, 0x0037, "DS"}, {0x0028, 0x0002, "US"}, {0x0028, 0x0004, "CS"},
      {0x0028, 0x0006, "US"}, {0x0028, 0x0008, "IS"}, {0x0028, 0x0010, "US"},
      {0x0028, 0x0011, "US"}, {0x0028, 0x0030, "DS"}, {0x0028, 0x0100, "US"},
      {0x0028, 0x0101, "US"}, {0x0028, 0x0102, "US"}, {0x0028, 0x0103, "US"},
      {0x0028, 0x1052, "DS"}, {0x0028, 0x1053, "DS"}};
  for (const Entry& e : kEntries) {
    if (e.group == group && e.element == element) return e.vr;
  }
  return nullptr;
}

bool is_long_vr(const std::string& vr) {
  return vr == "OB" || vr == "OW" || vr == "OF" || vr == "SQ" || vr == "UT" || vr == "UN" ||
         vr == "UC" || vr == "UR" || vr == "OD" || vr == "OL" || vr == "OV" || vr == "SV" ||
         vr == "UV";
}

bool is_dicom_vr(const std::string& vr) {
  static constexpr const char* kVrs[] = {"AE", "AS", "AT", "CS", "DA", "DS", "DT", "FL", "FD",
                                         "IS", "LO", "LT", "OB", "OD", "OF", "OL", "OV", "OW",
                                         "PN", "SH", "SL", "SQ", "SS", "ST", "SV", "TM", "UC",
                                         "UI", "UL", "UN", "UR", "US", "UT", "UV"};
  for (const char* v : kVrs) {
    if (vr == v) return true;
  }
  return false;
}

std::string tag_name(unsigned group, unsigned element) {
  char tag[16];
  std::snprintf(tag, sizeof tag, "(%04x,%04x)", group, element);
  return tag;
}

// One element's header: its tag, VR (empty in implicit VR), value length
// and where its value starts.
struct ElementHeader {
  unsigned group = 0, element = 0;
  std::string vr;
  std::uint64_t length = 0;
  std::size_t value = 0;
};

class DicomWalk {
 public:
  DicomWalk(const std::string& file, std::string bytes) : file_(file), bytes_(std::move(bytes)) {}

  void run() {
    if (bytes_.size() < 132 || bytes_.compare(128, 4, "DICM") != 0) {
      throw InputError(file_, "not a DICOM file (no \"DICM\" at byte 128)");
    }
    const std::size_t data_set = walk_file_meta();
    if (syntax_ == "1.2.840.10008.1.2.1.99") return;  // deflated: GDCM inflates it first
    big_endian_ = syntax_ == "1.2.840.10008.1.2.2";
    implicit_ = syntax_ == "1.2.840.10008.1.2";
    if (!implicit_ && !big_endian_ && syntax_.rfind("1.2.840.10008.1.2.1", 0) != 0 &&
        syntax_.rfind("1.2.840.10008.1.2.4", 0) != 0 &&
        syntax_.rfind("1.2.840.10008.1.2.5", 0) != 0) {
      // GDCM guesses the encoding of a syntax it does not know.
      throw InputError(file_, "an unknown DICOM transfer syntax \"" + syntax_.substr(0, 64) + "\"");
    }
    walk_data_set(data_set, bytes_.size(), 0, false);
  }

 private:
  unsigned u16(std::size_t at) const {
    const auto b0 = static_cast<unsigned>(static_cast<unsigned char>(bytes_[at]));
    const auto b1 = static_cast<unsigned>(static_cast<unsigned char>(bytes_[at + 1]));
    return big_endian_ ? b0 << 8 | b1 : b0 | b1 << 8;
  }
  std::uint64_t u32(std::size_t at) const {
    return big_endian_ ? std::uint64_t{u16(at)} << 16 | u16(at + 2)
                       : u16(at) | std::uint64_t{u16(at + 2)} << 16;
  }
  [[noreturn]] void ends_inside_element(std::size_t at) const {
    throw InputError(file_, "the file ends inside a DICOM element at byte " + std::to_string(at));
  }

  // The header of the element at `at` (at + 8 <= end is checked by the caller).
  ElementHeader read_header(std::size_t at, std::size_t end, bool meta) const {
    ElementHeader h;
    h.group = u16(at);
    h.element = u16(at + 2);
    if (implicit_ && !meta) {
      h.length = u32(at + 4);
      h.value = at + 8;
      return h;
    }
    const char v0 = bytes_[at + 4], v1 = bytes_[at + 5];
    h.vr = std::string{v0, v1};
    // A VR GDCM does not know sends it to its old-format reader, whose
    // assert() ends the process (fuzz_dicom: "EL").
    if (!std::isupper(static_cast<unsigned char>(v0)) ||
        !std::isupper(static_cast<unsigned char>(v1)) || !is_dicom_vr(h.vr)) {
      const bool printable = std::isprint(static_cast<unsigned char>(v0)) &&
                             std::isprint(static_cast<unsigned char>(v1));
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x%02x", static_cast<unsigned char>(v0),
                    static_cast<unsigned char>(v1));
      throw InputError(file_, "a malformed DICOM element at byte " + std::to_string(at) + " (VR " +
                                  (printable ? "\"" + h.vr + "\"" : std::string(hex)) +
                                  " is not one of DICOM's)");
    }
    // GDCM's meta reader assert()s on a sequence in group 2 (fuzz_dicom).
    if (meta && h.vr == "SQ") throw InputError(file_, "a sequence in the DICOM file meta group");
    // GDCM's ImageHelper assert()s that the elements it reads have their
    // dictionary VR (fuzz_dicom: NumberOfFrames given as something else).
    const char* expected = meta ? nullptr : image_element_vr(h.group, h.element);
    if (expected != nullptr && h.vr != expected) {
      throw InputError(file_, "DICOM element " + tag_name(h.group, h.element) + " has VR \"" +
                                  h.vr + "\", not its dictionary's \"" + expected + "\"");
    }
    if (is_long_vr(h.vr)) {
      if (at + 12 > end) ends_inside_element(at);
      h.length = u32(at + 8);
      h.value = at + 12;
    } else {
      h.length = u16(at + 6);
      h.value = at + 8;
    }
    return h;
  }

  // The file meta group (always explicit VR little endian): each element
  // whole within the file, its end where its group length says, a transfer
  // syntax. Returns where the data set starts. Found by fuzz_dicom: a
  // malformed group made GDCM fall back to its old-format reader, and a file
  // ending one byte after its last meta element made FileMetaInformation::Read
  // assert() reading the next tag.
  std::size_t walk_file_meta() {
    std::size_t at = 132;
    std::size_t meta_end = 0;  // from the group length (0002,0000), if given
    while (at + 8 <= bytes_.size() && u16(at) == 0x0002) {
      const ElementHeader h = read_header(at, bytes_.size(), true);
      if (h.length == kUndefinedLength) {
        throw InputError(file_, "a DICOM file meta element of undefined length");
      }
      if (h.value + h.length > bytes_.size()) {
        throw InputError(file_, "a DICOM element at byte " + std::to_string(at) + " declares " +
                                    std::to_string(h.length) + " bytes, more than the file holds");
      }
      if (h.element == 0x0000 && h.length == 4) {
        meta_end = h.value + 4 + static_cast<std::size_t>(u32(h.value));
      }
      if (h.element == 0x0010) {
        syntax_ = bytes_.substr(h.value, static_cast<std::size_t>(h.length));
        while (!syntax_.empty() && (syntax_.back() == '\0' || syntax_.back() == ' ')) {
          syntax_.pop_back();
        }
      }
      at = h.value + static_cast<std::size_t>(h.length);
    }
    if (at + 8 > bytes_.size()) {
      // Out of bytes inside the meta group, right after it (no data set),
      // or a few bytes into the data set's first element.
      if (meta_end == 0 || at < meta_end) {
        throw InputError(file_, "the file ends inside its DICOM file meta group (at byte " +
                                    std::to_string(at) + ")");
      }
      if (at < bytes_.size()) ends_inside_element(at);
      throw InputError(file_, "no DICOM data set after the file meta group");
    }
    // The meta group ends where its group length says, with a transfer
    // syntax (GDCM reads on from its own idea of both otherwise).
    if ((meta_end != 0 && at != meta_end) || syntax_.empty()) {
      throw InputError(file_, "a malformed DICOM file meta group (its length or transfer syntax)");
    }
    return at;
  }

  // The elements from `at` to `end` (a data set, or a sequence item's). An
  // item of undefined length ends at its delimiter (fffe,e00d); returns
  // where the walk stopped.
  std::size_t walk_data_set(std::size_t at, std::size_t end, int depth, bool until_delimiter) {
    while (at < end) {
      if (at + 8 > end) {
        if (depth == 0) ends_inside_element(at);
        throw InputError(file_, "a DICOM element at byte " + std::to_string(at) +
                                    " overruns the sequence item holding it");
      }
      if (u16(at) == 0xfffe) {
        if (until_delimiter && u16(at + 2) == 0xe00d) return at + 8;
        throw InputError(file_, "a DICOM item tag " + tag_name(u16(at), u16(at + 2)) +
                                    " where an element belongs, at byte " + std::to_string(at));
      }
      const ElementHeader h = read_header(at, end, false);
      if (h.length == kUndefinedLength) {
        // Only a sequence (SQ, UN holding one, any in implicit VR) or
        // encapsulated pixel data has an undefined length.
        if (h.vr.empty() || h.vr == "SQ" || h.vr == "UN") {
          at = walk_sequence(h.value, end, depth + 1, true, h.vr == "UN");
        } else if (h.vr == "OB" || h.vr == "OW") {
          at = walk_fragments(h.value, end);
        } else {
          throw InputError(file_, "DICOM element " + tag_name(h.group, h.element) + " with VR \"" +
                                      h.vr + "\" has an undefined length");
        }
        continue;
      }
      if (h.value + h.length > end) {
        throw InputError(file_, "a DICOM element at byte " + std::to_string(at) + " declares " +
                                    std::to_string(h.length) + " bytes, more than " +
                                    (depth == 0 ? "the file holds" : "its sequence item holds"));
      }
      const std::size_t value_end = h.value + static_cast<std::size_t>(h.length);
      // A sequence of defined length; in implicit VR (or as UN) a value
      // that opens with an item tag is one too: GDCM parses it as one.
      if (h.vr == "SQ" ||
          ((h.vr.empty() || h.vr == "UN") && starts_with_item(h.value, value_end))) {
        walk_sequence(h.value, value_end, depth + 1, false, h.vr == "UN");
      }
      at = value_end;
    }
    if (until_delimiter) {
      throw InputError(file_, "a DICOM sequence item of undefined length has no delimiter");
    }
    return at;
  }

  bool starts_with_item(std::size_t at, std::size_t end) const {
    return at + 8 <= end && u16(at) == 0xfffe && u16(at + 2) == 0xe000;
  }

  // The items of a sequence, from `at` to `end` or, of undefined length, to
  // its delimiter (fffe,e0dd). A UN sequence is implicit VR little endian.
  std::size_t walk_sequence(std::size_t at, std::size_t end, int depth, bool until_delimiter,
                            bool as_implicit) {
    if (depth > kMaxDepth) {
      throw InputError(file_, "DICOM sequences nested deeper than " + std::to_string(kMaxDepth));
    }
    const bool outer_implicit = implicit_, outer_big_endian = big_endian_;
    if (as_implicit) implicit_ = true, big_endian_ = false;
    while (at < end || until_delimiter) {
      if (at + 8 > end) {
        throw InputError(file_,
                         "the file ends inside a DICOM sequence at byte " + std::to_string(at));
      }
      const unsigned group = u16(at), element = u16(at + 2);
      const std::uint64_t length = u32(at + 4);
      if (until_delimiter && group == 0xfffe && element == 0xe0dd) {
        at += 8;
        break;
      }
      if (group != 0xfffe || element != 0xe000) {
        throw InputError(file_, "a DICOM sequence holds " + tag_name(group, element) +
                                    ", not an item, at byte " + std::to_string(at));
      }
      if (length == kUndefinedLength) {
        at = walk_data_set(at + 8, end, depth, true);
      } else {
        if (at + 8 + length > end) {
          throw InputError(file_, "a DICOM sequence item at byte " + std::to_string(at) +
                                      " declares " + std::to_string(length) +
                                      " bytes, more than holds it");
        }
        const std::size_t item_end = at + 8 + static_cast<std::size_t>(length);
        walk_data_set(at + 8, item_end, depth, false);
        at = item_end;
      }
    }
    implicit_ = outer_implicit;
    big_endian_ = outer_big_endian;
    return at;
  }

  // Encapsulated pixel data: items of defined length (the offset table,
  // then the fragments), then the delimiter. Found by fuzz_dicom: a fragment
  // declaring 1.9 GB, which GDCM allocated.
  std::size_t walk_fragments(std::size_t at, std::size_t end) const {
    while (true) {
      if (at + 8 > end) {
        throw InputError(file_, "the file ends inside its encapsulated pixel data at byte " +
                                    std::to_string(at));
      }
      const unsigned group = u16(at), element = u16(at + 2);
      const std::uint64_t length = u32(at + 4);
      if (group == 0xfffe && element == 0xe0dd) return at + 8;
      if (group != 0xfffe || element != 0xe000) {
        throw InputError(file_, "encapsulated pixel data holds " + tag_name(group, element) +
                                    ", not a fragment, at byte " + std::to_string(at));
      }
      if (length == kUndefinedLength || at + 8 + length > end) {
        throw InputError(file_, "a pixel data fragment at byte " + std::to_string(at) +
                                    " declares " + std::to_string(length) +
                                    " bytes, more than the file holds");
      }
      at += 8 + static_cast<std::size_t>(length);
    }
  }

  const std::string& file_;
  const std::string bytes_;
  std::string syntax_;
  bool big_endian_ = false;  // the data set's byte order (the meta group is little endian)
  bool implicit_ = false;
};

}  // namespace

void check_dicom_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  DicomWalk(file, std::string{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()})
      .run();
}

}  // namespace femesh::detail
