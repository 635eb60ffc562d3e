/**
 * Sizes an input file declares, checked against what the file can hold
 * before a VTK reader allocates for them or trusts them.
 *
 * Why: ParaView 5.11's VTK, as Debian builds it (without NDEBUG), aborts the
 * process when a data array cannot be allocated (vtkGenericDataArray's
 * allocation failure path calls abort()), so a 200-byte file that declares
 * 10^11 points, or an XML offsets array whose last value is 10^12, would end
 * ptrender; and its legacy reader writes past its buffer when a cell
 * section's cells do not fit the section's declared size. The fuzz target
 * (Testing/Fuzz) found both kinds; corpus/crash_vtk_* are its inputs.
 *
 * The rule: each count a reader allocates for is at most what the file could
 * hold. A number takes at least one byte in every encoding (a bit array's
 * element an eighth), so a count may not exceed 8 x the file's bytes; in a
 * compressed VTK XML file (a `compressor` attribute) 2^15 x. A file that
 * declares more gets one clear line (ptrender::Error, status 2) and no read.
 * Valid files are never refused: their counts are what they hold.
 */
#ifndef ptDeclaredSizes_h
#define ptDeclaredSizes_h

#include <string>

namespace ptrender
{
/**
 * A legacy .vtk file (older than version 5: the version 5 layout reads
 * typed arrays of declared sizes, which the count rule covers): POINTS,
 * CELL_TYPES, POINT_DATA and CELL_DATA counts, attribute arrays (SCALARS,
 * COLOR_SCALARS, VECTORS, NORMALS, TENSORS, TEXTURE_COORDINATES, a
 * LOOKUP_TABLE's size), FIELD arrays, DIMENSIONS and X/Y/Z_COORDINATES
 * against the count rule; every cell section (CELLS, POLYGONS, LINES,
 * VERTICES, TRIANGLE_STRIPS, ASCII or binary) holding its n cells in exactly
 * its declared numbers; CELL_TYPES declaring as many cells as CELLS; each
 * polyhedron (type 42) a face stream its ids hold (VTK walks it unbounded),
 * in version 5 too, whose OFFSETS must rise within the CONNECTIVITY.
 * Keywords are found as the reader finds them: a word of at most 255
 * characters compared in lower case by its first letters ("CELLSd" is a
 * cell section to VTK), followed by the numbers it declares; a word
 * followed by anything else is a name, not a header.
 */
void CheckLegacyDeclaredSizes(const std::string& path);

/**
 * A VTK XML file: a Piece's NumberOfPoints, NumberOfCells (and Verts,
 * Lines, Strips, Polys) and Extent, WholeExtent, each DataArray's
 * NumberOfComponents times its tuples (NumberOfTuples, or its section's
 * points or cells), and an ASCII offsets array's values (the reader
 * allocates connectivity for the last one), and ASCII polyhedra: the walk
 * of the faces array by each polyhedron's face and point counts stays
 * within it. Stops at AppendedData (raw bytes follow); binary inline
 * blocks (their headers, binary faces) are left to the reader. The files a
 * parallel file's Pieces (Source) or a composite file's DataSets (file)
 * name are checked too, legacy or XML, four levels deep.
 */
void CheckXMLDeclaredSizes(const std::string& path);
}

#endif
