// Data lines of an .inp file; see inp_lines.hpp.
#include "femesh/io/inp_lines.hpp"

#include "femesh/io/format_inp_number.hpp"

namespace femesh {

void append_inp_number(std::string& out, double x) {
  char buf[kInpMaxNumberChars];
  out.append(buf, format_inp_number(x, buf));
}

void append_inp_node_lines(TextChunks& chunks, std::span<const Vec3> nodes, Index first_id) {
  append_in_chunks(chunks, nodes.size(), 72, [&](std::string& out, size_t first, size_t last) {
    for (size_t i = first; i < last; ++i) {
      append_int(out, static_cast<std::int64_t>(i) + first_id);
      for (int d = 0; d < 3; ++d) {
        out += ',';
        append_inp_number(out, nodes[i][d]);
      }
      out += '\n';
    }
  });
}

void append_inp_element_lines(TextChunks& chunks, std::span<const Index> connectivity,
                              int nodes_per_element, Index first_id, Index node_id_offset) {
  const size_t k = static_cast<size_t>(nodes_per_element);
  const size_t count = connectivity.size() / k;
  append_in_chunks(chunks, count, 9 * (k + 1), [&](std::string& out, size_t first, size_t last) {
    for (size_t e = first; e < last; ++e) {
      append_int(out, static_cast<std::int64_t>(e) + first_id);
      const Index* n = connectivity.data() + e * k;
      for (size_t i = 0; i < k; ++i) {
        out += ',';
        // The id and 15 nodes fill a line; the rest continue on the next.
        if (i == kInpEntriesPerLine - 1) out += '\n';
        append_int(out, static_cast<std::int64_t>(n[i]) + node_id_offset);
      }
      out += '\n';
    }
  });
}

void append_inp_id_lines(TextChunks& chunks, std::span<const Index> ids, Index id_offset) {
  const size_t num_lines = (ids.size() + kInpEntriesPerLine - 1) / kInpEntriesPerLine;
  append_in_chunks(chunks, num_lines, 120, [&](std::string& out, size_t first, size_t last) {
    for (size_t l = first; l < last; ++l) {
      const size_t begin = l * kInpEntriesPerLine;
      const size_t end = std::min(ids.size(), begin + kInpEntriesPerLine);
      for (size_t i = begin; i < end; ++i) {
        if (i > begin) out += ',';
        append_int(out, static_cast<std::int64_t>(ids[i]) + id_offset);
      }
      out += '\n';
    }
  });
}

std::optional<Index> arithmetic_step(std::span<const Index> ids) {
  if (ids.size() < 2) return std::nullopt;
  const Index step = ids[1] - ids[0];
  if (step < 1) return std::nullopt;
  for (size_t i = 2; i < ids.size(); ++i) {
    if (ids[i] - ids[i - 1] != step) return std::nullopt;
  }
  return step;
}

void append_inp_set(TextChunks& chunks, std::string_view keyword, std::span<const Index> ids,
                    Index id_offset) {
  std::string head(keyword);
  if (const std::optional<Index> step = arithmetic_step(ids)) {
    head += ", GENERATE\n";
    append_int(head, static_cast<std::int64_t>(ids.front()) + id_offset);
    head += ',';
    append_int(head, static_cast<std::int64_t>(ids.back()) + id_offset);
    head += ',';
    append_int(head, *step);
    head += '\n';
    chunks.push_back(std::move(head));
    return;
  }
  head += '\n';
  chunks.push_back(std::move(head));
  append_inp_id_lines(chunks, ids, id_offset);
}

}  // namespace femesh
