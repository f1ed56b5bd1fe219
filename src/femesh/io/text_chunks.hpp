// Building large text files fast: numbers appended without locale or
// allocation, items formatted in parallel chunks, and the chunks written one
// after another to a temporary file that is renamed over the destination.
//
// Every bulk writer (.inp, .msh, .feb) formats its node and element lines with
// format_in_chunks, so that a 10^6-element model is formatted on all cores and
// never copied into one big string. Cost: O(bytes), no per-item allocation
// (each chunk reserves its estimated size once).
#pragma once

#include <tbb/parallel_for.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace femesh {

// The text of a file as consecutive pieces (a header, chunks of lines, ...).
using TextChunks = std::vector<std::string>;

inline constexpr std::size_t kItemsPerChunk = 32768;  // items formatted by one task

inline void append_int(std::string& out, std::int64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, r.ptr);
}

// The shortest decimal that reads back as exactly x (std::to_chars); at most
// 24 characters. For formats without a field width (.msh, .feb).
inline void append_shortest(std::string& out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), x);
  out.append(buf, r.ptr);
}

// Appends the text of items [0, count) to `chunks`, formatted in parallel
// chunks of kItemsPerChunk items: format(out, first, last) appends the text of
// items [first, last) to out; bytes_per_item is the reservation estimate.
template <class Format>
void append_in_chunks(TextChunks& chunks, std::size_t count, std::size_t bytes_per_item,
                      Format&& format) {
  const std::size_t first_chunk = chunks.size();
  chunks.resize(first_chunk + (count + kItemsPerChunk - 1) / kItemsPerChunk);
  tbb::parallel_for(std::size_t{0}, chunks.size() - first_chunk, [&](std::size_t c) {
    const std::size_t first = c * kItemsPerChunk, last = std::min(count, first + kItemsPerChunk);
    std::string& out = chunks[first_chunk + c];
    out.reserve((last - first) * bytes_per_item);
    format(out, first, last);
  });
}

// Total size in bytes.
std::size_t text_size(const TextChunks& chunks);

// Writes the chunks in order to `path`, atomically (core/atomic_write.hpp).
// Throws InputError naming `path` when the file cannot be written.
void write_text_chunks(const std::filesystem::path& path, const TextChunks& chunks);

}  // namespace femesh
