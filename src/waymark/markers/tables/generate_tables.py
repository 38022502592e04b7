#!/usr/bin/env python3
"""Writes the C++ marker tables of src/waymark/markers/tables/ from the dictionaries JSON.

Usage: generate_tables.py [--check] [DICTIONARIES_FOLDER]

DICTIONARIES_FOLDER holds the schema_version 1 files described by its README.md (default:
data/dictionaries at the repository root). Writes, next to this script, one <family>.cc per
family, registry.cc (the list of all families) and tables.cmake (the list of sources for CMake).
Output depends only on the input files, so a second run gives identical bytes. Standard library
only.

--check writes nothing: it exits with status 1, naming the files, when any file next to this
script differs from what would be written (a table edited by hand, or a dictionary or the
generator changed without regenerating). ctest runs it as markers/generate_tables.

Every family is reduced to one layout description shared by ArUco and AprilTag: a square grid
of grid_cells x grid_cells cells (the printed square, quiet zone excluded), a cell map of fixed
black / fixed white / data cells, the cell of every data bit (bit 0 = the code's MSB), and the
detectable border square inside the grid.
"""

import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_SOURCE = os.path.normpath(os.path.join(HERE, "../../../../data/dictionaries"))

# waymark family name (grammar in markers/family.h) <- dictionaries file name, in the order
# marker_family_names() lists them. OpenCV's DICT_APRILTAG_* files are deliberately absent:
# they are the apriltag_* sets rotated by 180 degrees (see family.h).
FAMILIES = [(f"aruco_{n}x{n}_{count}", f"DICT_{n}X{n}_{count}")
            for n in (4, 5, 6, 7) for count in (50, 100, 250, 1000)] + [
    ("aruco_original", "DICT_ARUCO_ORIGINAL"),
    ("aruco_mip_36h12", "DICT_ARUCO_MIP_36h12"),
    ("apriltag_16h5", "tag16h5"),
    ("apriltag_25h9", "tag25h9"),
    ("apriltag_36h10", "tag36h10"),
    ("apriltag_36h11", "tag36h11"),
    ("apriltag_41h12", "tagStandard41h12"),
    ("apriltag_52h13", "tagStandard52h13"),
    ("apriltag_circle21h7", "tagCircle21h7"),
    ("apriltag_circle49h12", "tagCircle49h12"),
    ("apriltag_custom48h12", "tagCustom48h12"),
    ("artag", "ARTAG"),
]

# Provenance the dictionaries README asks to keep with any table generated from the file.
EXTRA_PROVENANCE = {
    "ARTAG": (
        "Code list from pal-robotics/aruco_ros @fb95d1e7c4434110fb68fc45f86d6f44861ec5e2 "
        "aruco/src/aruco/dictionary.cpp (ArUco 3.x by R. Munoz-Salinas; file header GPLv3). Only "
        "the list of numbers is used (factual data); danielpaul/js-aruco2 "
        "src/dictionaries/artag.js @3aa00b655ad01cd6f7915992c640bc5f95913a69 credits the same "
        "list as BSD-2-Clause (R. Munoz-Salinas 2017). ArUco's table has 1024 entries; id 1023 "
        "duplicates id 57 and is dropped (ids 0..1022 kept in source order). The ids are ArUco's "
        "ARTAG ids, not necessarily Fiala's ARTag ids."),
}

BLACK, WHITE, DATA = "#", ".", "d"
# Printed black by libapriltag's apriltag_to_image but transparent (white on paper) in the
# apriltag-imgs PNGs and in ViSP's renders: the tagCircle cells outside the circle, outside the
# black ring around the border square. A detector must accept either colour there.
EITHER = "x"


class TableError(Exception):
    pass


def aruco_layout(d):
    if d["bit_order"] != "row_major_msb_first":
        raise TableError(f"{d['name']}: unexpected bit_order {d['bit_order']}")
    n, b = d["marker_bits"], d["border_bits"]
    if n * n != d["nbits"] or b < 1:
        raise TableError(f"{d['name']}: marker_bits {n} / border_bits {b} do not fit nbits")
    width = n + 2 * b
    cells = [[BLACK] * width for _ in range(width)]
    bits = []
    for i in range(d["nbits"]):
        x, y = b + i % n, b + i // n
        cells[y][x] = DATA
        bits.append((x, y))
    # The border's outer edge is the printed square's edge: a dark square on light paper.
    return width, cells, bits, 0, width, False


def apriltag_layout(d):
    if d["bit_order"] != "apriltag_bit_xy_msb_first":
        raise TableError(f"{d['name']}: unexpected bit_order {d['bit_order']}")
    layout = d["layout"]
    total, at_border = layout["total_width"], layout["width_at_border"]
    reversed_border = layout["reversed_border"]
    shift = (total - at_border) // 2
    # The rendering rule of the dictionaries README (= libapriltag's apriltag_to_image): the
    # one-cell ring of side ring_side at (ring_at, ring_at) is white, every other non-data cell
    # black.
    ring_side = at_border + (0 if reversed_border else 2)
    ring_at = (total - ring_side) // 2
    ring_end = ring_at + ring_side - 1
    cells = [[BLACK] * total for _ in range(total)]
    for y in range(total):
        for x in range(total):
            inside = ring_at <= x <= ring_end and ring_at <= y <= ring_end
            on_ring = inside and (x in (ring_at, ring_end) or y in (ring_at, ring_end))
            if on_ring:
                cells[y][x] = WHITE
    bits = []
    for bx, by in zip(layout["bit_x"], layout["bit_y"]):
        x, y = bx + shift, by + shift
        if not (0 <= x < total and 0 <= y < total) or cells[y][x] == DATA:
            raise TableError(f"{d['name']}: bit cell ({x}, {y}) is outside the grid or repeated")
        cells[y][x] = DATA
        bits.append((x, y))
    if reversed_border:
        # Fixed cells beyond the black ring around the white one (only the tagCircle families
        # have them) are the ones the circle leaves out.
        black_at, black_end = ring_at - 1, ring_end + 1
        for y in range(total):
            for x in range(total):
                beyond = not (black_at <= x <= black_end and black_at <= y <= black_end)
                if beyond and cells[y][x] == BLACK:
                    cells[y][x] = EITHER
    # Outer rings that are all white paper are quiet zone, not part of the printed square
    # (the classic families' white ring); a ring that holds data bits is kept.
    crop = 0
    while crop < total // 2 and all(
            cells[y][x] == WHITE for y in range(crop, total - crop)
            for x in range(crop, total - crop)
            if min(x, y) == crop or max(x, y) == total - 1 - crop):
        crop += 1
    width = total - 2 * crop
    cells = [row[crop:total - crop] for row in cells[crop:total - crop]]
    bits = [(x - crop, y - crop) for x, y in bits]
    # The detected quad is the square of side width_at_border centred in the grid: the outer
    # edge of the black border (classic), or the edge between the outer black ring and the
    # inner white ring (reversed borders: a light square on a dark ring).
    return width, cells, bits, (width - at_border) // 2, at_border, reversed_border


def check_rotation_closed(name, width, cells):
    for y in range(width):
        for x in range(width):
            rx, ry = y, width - 1 - x
            if (cells[y][x] == DATA) != (cells[ry][rx] == DATA):
                raise TableError(f"{name}: the data cells are not closed under a 90 degree turn")


def load_family(folder, file_stem):
    path = os.path.join(folder, file_stem + ".json")
    with open(path, encoding="utf-8") as f:
        d = json.load(f)
    if d.get("schema_version") != 1:
        raise TableError(f"{path}: schema_version {d.get('schema_version')} is not 1")
    if d["name"] != file_stem:
        raise TableError(f"{path}: name {d['name']} differs from the file name")
    codes = [int(c, 16) for c in d["codes"]]
    if len(codes) != d["ncodes"] or not 0 < d["nbits"] <= 64:
        raise TableError(f"{path}: ncodes/nbits do not match the code list")
    if any(c >> d["nbits"] for c in codes) or len(set(codes)) != len(codes):
        raise TableError(f"{path}: a code is too wide or repeated")
    if d["family_type"] == "aruco":
        layout = aruco_layout(d)
    elif d["family_type"] == "apriltag":
        layout = apriltag_layout(d)
    else:
        raise TableError(f"{path}: unknown family_type {d['family_type']}")
    check_rotation_closed(d["name"], layout[0], layout[1])
    return d, codes, layout


def cxx_string(text):
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def wrap(text, prefix, width=100):
    lines, line = [], prefix
    for word in text.split():
        if len(line) + 1 + len(word) > width and line != prefix:
            lines.append(line)
            line = prefix
        line += (" " if line != prefix else "") + word
    lines.append(line)
    return lines


def provenance_text(d):
    source = d["source"]
    parts = []
    if "library" in source:
        parts.append(f"{source['library']} {source['version']}")
    else:
        parts.append(f"{source['repo']} @{source['commit']} {source['path']}")
    parts.append(f"licence: {source['license']}")
    text = "; ".join(parts) + "."
    if d["name"] in EXTRA_PROVENANCE:
        text += " " + EXTRA_PROVENANCE[d["name"]]
    return text


def family_source(name, file_stem, d, codes, layout):
    width, cells, bits, border_offset, border_side, white_inside = layout
    digits = (d["nbits"] + 3) // 4
    out = [
        f"// generated by generate_tables.py from {file_stem}.json (schema_version 1); do not edit",
        "// clang-format off",
    ]
    out += wrap(f"Family {name}: {d['ncodes']} codes of {d['nbits']} bits, min Hamming distance "
                f"{d['min_hamming']} (rotation-aware, computed; declared by the origin: "
                f"{d['min_hamming_declared']}).", "// ")
    out += wrap("Provenance: " + provenance_text(d), "// ")
    for key in sorted(d["source"]):
        out += wrap(f"source.{key}: {d['source'][key]}", "// ")
    for alias in d["aliases"]:
        out += wrap(f"alias: {alias}", "// ")
    for note in d["notes"]:
        out += wrap(f"note: {note}", "// ")
    out += [
        "",
        "#include <cstdint>",
        "",
        "#include <waymark/markers/internal/family_table.h>",
        "",
        f"namespace waymark::internal::tables::{name} {{",
        "namespace {",
        "",
        "// Printed grid, top row first: '#' black, '.' white, 'd' data bit, 'x' printed black,",
        "// either colour when read (outside a tagCircle's circle).",
        "constexpr std::string_view kCellMap =",
    ]
    out += [f"    {cxx_string(''.join(row))}" for row in cells]
    out[-1] += ";"
    out += ["", "// Cell (x, y) of bit i; bit 0 is the code's most significant bit.",
            "constexpr TableCell kBitCells[] = {"]
    pairs = [f"{{{x}, {y}}}," for x, y in bits]
    for start in range(0, len(pairs), 8):
        out.append("    " + " ".join(pairs[start:start + 8]))
    out += ["};", "", "// Id k is kCodes[k]; a set bit is a white cell.",
            "constexpr std::uint64_t kCodes[] = {"]
    per_line = max(1, 96 // (digits + 4))
    literals = [f"0x{c:0{digits}x}," for c in codes]
    for start in range(0, len(literals), per_line):
        out.append("    " + " ".join(literals[start:start + per_line]))
    out += ["};", "", "}  // namespace", "", "extern const FamilyTable kTable;",
            "const FamilyTable kTable = {"]
    out += [
        f"    .name = {cxx_string(name)},",
        f"    .source_file = {cxx_string(file_stem + '.json')},",
        "    .provenance =",
    ]
    out += [f"        {cxx_string(line + ' ')}" for line in
            wrap(provenance_text(d), "", 88)]
    out[-1] = out[-1][:-2] + '",'
    out += [
        f"    .bit_count = {d['nbits']},",
        f"    .min_hamming = {d['min_hamming']},",
        f"    .grid_cells = {width},",
        "    .cell_map = kCellMap,",
        "    .bit_cells = kBitCells,",
        f"    .border_offset_cells = {border_offset},",
        f"    .border_side_cells = {border_side},",
        f"    .border_white_inside = {'true' if white_inside else 'false'},",
        "    .codes = kCodes,",
        "};",
        "",
        f"}}  // namespace waymark::internal::tables::{name}",
        "",
    ]
    return "\n".join(out)


def registry_source(names):
    out = [
        "// generated by generate_tables.py from the dictionaries folder (schema_version 1); "
        "do not edit",
        "// clang-format off",
        "",
        "#include <waymark/markers/internal/family_table.h>",
        "",
    ]
    for name in names:
        out.append(f"namespace waymark::internal::tables::{name} {{ extern const FamilyTable "
                   f"kTable; }}")
    out += ["", "namespace waymark::internal {", "",
            "std::span<const FamilyTable* const> family_tables() {",
            "  static constexpr const FamilyTable* kTables[] = {"]
    out += [f"      &tables::{name}::kTable," for name in names]
    out += ["  };", "  return kTables;", "}", "", "}  // namespace waymark::internal", ""]
    return "\n".join(out)


def cmake_source(names):
    out = ["# generated by generate_tables.py; do not edit",
           "set(WAYMARK_MARKER_TABLE_SOURCES"]
    out += [f"    tables/{name}.cc" for name in names + ["registry"]]
    out += [")", ""]
    return "\n".join(out)


def write_if_changed(path, text):
    data = text.encode("ascii")
    if os.path.exists(path):
        with open(path, "rb") as f:
            if f.read() == data:
                return
    temporary = path + ".tmp"
    with open(temporary, "wb") as f:
        f.write(data)
    os.replace(temporary, path)


def differs(path, text):
    if not os.path.exists(path):
        return True
    with open(path, "rb") as f:
        return f.read() != text.encode("ascii")


def main(argv):
    args = argv[1:]
    check = "--check" in args
    args = [a for a in args if a != "--check"]
    if len(args) > 1 or (args and args[0].startswith("-")):
        print(__doc__)
        return 2
    folder = args[0] if args else DEFAULT_SOURCE
    if not os.path.isdir(folder):
        print(f"error: dictionaries folder {folder} not found; pass it as the first argument",
              file=sys.stderr)
        return 1
    try:
        outputs = {}
        for name, file_stem in FAMILIES:
            d, codes, layout = load_family(folder, file_stem)
            outputs[name + ".cc"] = family_source(name, file_stem, d, codes, layout)
    except (TableError, OSError, KeyError, ValueError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    names = [name for name, _ in FAMILIES]
    outputs["registry.cc"] = registry_source(names)
    outputs["tables.cmake"] = cmake_source(names)
    if check:
        stale = [f for f, text in outputs.items() if differs(os.path.join(HERE, f), text)]
        if stale:
            print(f"error: not what generate_tables.py writes from {folder}: "
                  f"{', '.join(stale)} in {HERE}; do not edit the tables by hand: run "
                  "generate_tables.py and commit its output", file=sys.stderr)
            return 1
        print(f"{len(outputs)} generated files in {HERE} match {folder}")
        return 0
    for file_name, text in outputs.items():
        write_if_changed(os.path.join(HERE, file_name), text)
    print(f"wrote {len(names)} family tables to {HERE}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
