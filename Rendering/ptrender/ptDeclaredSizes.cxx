#include "ptDeclaredSizes.h"

#include "ptScene.h" // For ptrender::Error

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <vector>

#include <sys/stat.h>

#include "vtksys/SystemTools.hxx"

namespace ptrender
{
namespace
{
constexpr long long Unbounded = std::numeric_limits<long long>::max();

/// a x b for declared counts, saturated instead of overflowing; -1 if
/// either is negative.
long long Product(long long a, long long b)
{
  if (a < 0 || b < 0)
  {
    return -1;
  }
  if (a == 0 || b == 0)
  {
    return 0;
  }
  return a > Unbounded / b ? Unbounded : a * b;
}

long long FileBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  return in ? static_cast<long long>(in.tellg()) : 0;
}

/// The count rule of ptDeclaredSizes.h: refuses `elements` above `limit`.
void Bound(const std::string& path, const std::string& what, long long elements, long long limit,
  long long fileBytes)
{
  if (elements < 0)
  {
    throw Error(2, path + ": " + what + ": a negative count");
  }
  if (elements > limit)
  {
    throw Error(2, path + ": " + what + ": more than the file's " + std::to_string(fileBytes) +
        " bytes can hold");
  }
}

/// A big-endian integer of `bytes` (4 or 8) bytes, as legacy binary files store them.
long long BigEndian(const unsigned char* b, int bytes)
{
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i)
  {
    v = (v << 8) | b[i];
  }
  return bytes == 4 ? static_cast<long long>(static_cast<std::int32_t>(v))
                    : static_cast<long long>(v);
}

/**
 * Whether a polyhedron's ids are a face stream VTK can walk: vtkUnstructuredGrid::
 * SetCells (DecomposeAPolyhedronCell) reads the first id as the number of
 * faces, then each face's count and ids, with no bound, so a cell with no
 * ids, or faces that run past its ids, reads and copies beyond them (a
 * segfault in ptrender for a polyhedron of no ids).
 */
bool FaceStreamFits(const std::vector<long long>& ids)
{
  if (ids.empty())
  {
    return false;
  }
  std::size_t at = 1;
  for (long long face = 0; face < ids[0]; ++face)
  {
    if (at >= ids.size() || ids[at] < 0 ||
      static_cast<unsigned long long>(ids[at]) > ids.size() - at - 1)
    {
      return false;
    }
    at += 1 + static_cast<std::size_t>(ids[at]);
  }
  return true;
}

/// Reads a legacy file's words as vtkDataReader::ReadString does.
class LegacyScan
{
public:
  explicit LegacyScan(const std::string& path)
    : Path(path)
    , In(path, std::ios::binary)
    , Bytes(FileBytes(path))
  {
  }

  void Run();

private:
  bool Word(std::string& word) { return static_cast<bool>(this->In >> std::setw(255) >> word); }

  /// The next number if it is an integer, or false with the stream where it was.
  bool Integer(long long& value)
  {
    const auto at = this->In.tellg();
    if (this->In >> value)
    {
      return true;
    }
    this->In.clear();
    this->In.seekg(at);
    return false;
  }

  void Count(const std::string& what, long long elements, bool bits = false)
  {
    Bound(this->Path, what, elements, bits ? Product(8, this->Bytes) : this->Bytes, this->Bytes);
  }

  [[noreturn]] void Refuse(const std::string& what) { throw Error(2, this->Path + ": " + what); }

  /// A binary section's `bytes` raw bytes, after the rest of its header
  /// line; false, the stream cleared, if the file ends first.
  bool RawBytes(std::size_t bytes, std::vector<unsigned char>& raw)
  {
    this->In.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    raw.resize(bytes);
    if (!this->In.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(bytes)))
    {
      this->In.clear();
      return false;
    }
    return true;
  }

  bool Keyword(const char* keyword) const
  {
    return this->LowerWord.compare(0, std::strlen(keyword), keyword) == 0;
  }

  /// "cells", "polygons", ... if the word is a cell section's keyword.
  const char* CellSectionKeyword() const
  {
    for (const char* keyword : { "cells", "polygons", "lines", "vertices", "triangle_strips" })
    {
      if (this->Keyword(keyword))
      {
        return keyword;
      }
    }
    return nullptr;
  }

  void CellSection(const char* keyword);
  void Version5Cells(long long n, long long size);
  void CellTypes(long long n);
  void FieldArrayHeader(const std::string& name);

  std::string Path;
  std::ifstream In;
  long long Bytes;
  std::string LowerWord; // the word being read, in lower case
  bool Binary = false;
  bool Version5 = false;
  long long Attributes = 0; // the last POINT_DATA or CELL_DATA count
  long long CellsDeclared = -1;
  long long TypesDeclared = -1;
  /// For each cell of the CELLS section, whether its ids are a face stream
  /// (FaceStreamFits): CELL_TYPES says which must be.
  std::vector<bool> FaceStreams;
};

void LegacyScan::Run()
{
  std::string line;
  std::getline(this->In, line);
  int major = 0, minor = 0;
  this->Version5 =
    std::sscanf(line.c_str(), "# vtk DataFile Version %d.%d", &major, &minor) == 2 && major >= 5;
  std::getline(this->In, line); // the title
  std::string word;
  if (!this->Word(word))
  {
    return;
  }
  this->Binary = vtksys::SystemTools::LowerCase(word).rfind("binary", 0) == 0;
  bool afterScalars = false;
  while (this->Word(word))
  {
    this->LowerWord = vtksys::SystemTools::LowerCase(word);
    long long n = 0, m = 0, k = 0;
    std::string name, type;
    const bool scalars = this->Keyword("scalars");
    if (this->Keyword("points"))
    {
      if (this->Integer(n))
      {
        this->Count("POINTS " + std::to_string(n), Product(3, n));
      }
    }
    else if (const char* section = this->CellSectionKeyword())
    {
      this->CellSection(section);
    }
    else if (this->Keyword("cell_types"))
    {
      if (this->Integer(n))
      {
        this->Count("CELL_TYPES " + std::to_string(n), n);
        this->TypesDeclared = n;
        this->CellTypes(n);
      }
    }
    else if (this->Keyword("point_data") || this->Keyword("cell_data"))
    {
      if (this->Integer(n))
      {
        const std::string keyword = this->LowerWord.substr(0, this->Keyword("cell_data") ? 9 : 10);
        this->Count(vtksys::SystemTools::UpperCase(keyword) + " " + std::to_string(n), n);
        this->Attributes = n;
      }
    }
    else if (scalars)
    {
      // SCALARS name type [components]
      if (this->Word(name) && this->Word(type))
      {
        const bool hasComponents = this->Integer(n);
        this->Count("SCALARS " + name + " with " + std::to_string(hasComponents ? n : 1) +
            " components", Product(this->Attributes, hasComponents ? n : 1),
          vtksys::SystemTools::LowerCase(type) == "bit");
      }
    }
    else if (this->Keyword("color_scalars"))
    {
      if (this->Word(name) && this->Integer(n))
      {
        this->Count("COLOR_SCALARS " + name + " " + std::to_string(n), Product(this->Attributes, n));
      }
    }
    else if (this->Keyword("vectors") || this->Keyword("normals") || this->Keyword("tensors"))
    {
      this->Word(name);
      this->Count(vtksys::SystemTools::UpperCase(this->LowerWord.substr(0, 7)) + " " + name,
        Product(this->Attributes, this->Keyword("tensors") ? 9 : 3));
    }
    else if (this->Keyword("texture_coordinates"))
    {
      if (this->Word(name) && this->Integer(n))
      {
        this->Count("TEXTURE_COORDINATES " + name + " " + std::to_string(n),
          Product(this->Attributes, n));
      }
    }
    else if (this->Keyword("lookup_table"))
    {
      // Within SCALARS: "LOOKUP_TABLE name", its values follow; on its own:
      // "LOOKUP_TABLE name size" and size RGBA entries.
      if (this->Word(name) && !afterScalars && this->Integer(n))
      {
        this->Count("LOOKUP_TABLE " + name + " " + std::to_string(n), Product(4, n));
      }
    }
    else if (this->Keyword("field"))
    {
      if (this->Word(name) && this->Integer(n))
      {
        this->Count("FIELD " + name + " " + std::to_string(n), n);
      }
    }
    else if (this->Keyword("x_coordinates") || this->Keyword("y_coordinates") ||
      this->Keyword("z_coordinates"))
    {
      if (this->Integer(n))
      {
        const std::string keyword = vtksys::SystemTools::UpperCase(this->LowerWord.substr(0, 13));
        this->Count(keyword + " " + std::to_string(n), n);
      }
    }
    else if (this->Keyword("dimensions"))
    {
      if (this->Integer(n) && this->Integer(m) && this->Integer(k))
      {
        this->Count("DIMENSIONS " + std::to_string(n) + " " + std::to_string(m) + " " +
            std::to_string(k), Product(Product(n, m), k));
      }
    }
    else
    {
      char* end = nullptr;
      std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end)
      {
        this->FieldArrayHeader(word); // a word that is not a number: a name, maybe of an array
      }
    }
    if (this->CellsDeclared >= 0 && this->TypesDeclared >= 0 &&
      this->CellsDeclared != this->TypesDeclared)
    {
      this->Refuse("CELLS declares " + std::to_string(this->CellsDeclared) + " cells, CELL_TYPES " +
        std::to_string(this->TypesDeclared));
    }
    afterScalars = scalars;
  }
}

/**
 * A FIELD array's header, "name components tuples type": a name followed
 * by two integers and one of VTK's type names.
 */
void LegacyScan::FieldArrayHeader(const std::string& name)
{
  static const char* const types[] = { "bit", "unsigned_char", "char", "signed_char", "short",
    "unsigned_short", "int", "unsigned_int", "long", "unsigned_long", "vtktypeint64",
    "vtktypeuint64", "float", "double", "vtkidtype", "string", "utf8_string", "variant" };
  const auto at = this->In.tellg();
  long long components = 0, tuples = 0;
  std::string type;
  if (this->Integer(components) && this->Integer(tuples) && this->Word(type))
  {
    type = vtksys::SystemTools::LowerCase(type);
    if (std::any_of(std::begin(types), std::end(types), [&](const char* t) { return type == t; }))
    {
      this->Count("array " + name + " of " + std::to_string(components) + " x " +
          std::to_string(tuples), Product(components, tuples), type == "bit");
      return;
    }
  }
  this->In.clear();
  this->In.seekg(at);
}

/**
 * "CELLS n size" and the like. Before version 5 the reader reads each cell's
 * count and ids into the next of `size` ints (ASCII) or reads `size` ints and
 * walks them by the counts (binary), with no bound; so the cells must be
 * exactly n counts each followed by its ids, `size` numbers in all. A
 * number that does not parse inside the declared size stops the reader with
 * its own error (or is a name's neighbour, not a section): left to it.
 */
void LegacyScan::CellSection(const char* keyword)
{
  const auto afterWord = this->In.tellg();
  long long n = -1, size = -1;
  if (!this->Integer(n) || !this->Integer(size))
  {
    this->In.clear();
    this->In.seekg(afterWord);
    return;
  }
  const std::string what =
    vtksys::SystemTools::UpperCase(keyword) + " " + std::to_string(n) + " " + std::to_string(size);
  if (n < 0 || size < 0)
  {
    this->Refuse("malformed cell section header '" + what + "'");
  }
  this->Count(what, std::max(n, size));
  const bool cells = std::strcmp(keyword, "cells") == 0;
  if (cells)
  {
    this->FaceStreams.assign(static_cast<std::size_t>(n), false);
  }
  if (this->Version5)
  {
    if (cells)
    {
      this->Version5Cells(n, size);
    }
    return;
  }
  std::vector<long long> ids; // the cell's, kept for FaceStreams
  const auto doesNotFit = [&](long long c) {
    this->Refuse(what + ": cell " + std::to_string(c) + " does not fit in the " +
      std::to_string(size) + " numbers the section declares");
  };
  if (this->Binary)
  {
    std::vector<unsigned char> bytes;
    if (!this->RawBytes(static_cast<std::size_t>(size) * 4, bytes))
    {
      this->In.seekg(0, std::ios::end);
      return; // a short file: the reader says so
    }
    long long c = 0;
    for (long long used = 0; used < size; ++c)
    {
      const unsigned char* b = &bytes[static_cast<std::size_t>(used) * 4];
      const long long count = BigEndian(b, 4);
      if (count < 0 || count > size - used - 1)
      {
        doesNotFit(c);
      }
      if (cells && c < n)
      {
        ids.resize(static_cast<std::size_t>(count));
        for (long long i = 0; i < count; ++i)
        {
          ids[static_cast<std::size_t>(i)] = BigEndian(b + 4 * (i + 1), 4);
        }
        this->FaceStreams[static_cast<std::size_t>(c)] = FaceStreamFits(ids);
      }
      used += 1 + count;
    }
    if (c != n)
    {
      this->Refuse(what + ": its numbers hold " + std::to_string(c) + " cells");
    }
  }
  else
  {
    long long used = 0;
    bool parsed = true;
    for (long long c = 0; c < n && parsed; ++c)
    {
      long long count = -1;
      if (used >= size)
      {
        doesNotFit(c);
      }
      if (!(this->In >> count))
      {
        parsed = false;
        break;
      }
      if (count < 0 || count > size - used - 1)
      {
        doesNotFit(c);
      }
      used += 1 + count;
      ids.resize(static_cast<std::size_t>(count));
      for (long long i = 0; i < count && parsed; ++i)
      {
        parsed = static_cast<bool>(this->In >> ids[static_cast<std::size_t>(i)]);
      }
      if (cells && parsed)
      {
        this->FaceStreams[static_cast<std::size_t>(c)] = FaceStreamFits(ids);
      }
    }
    if (!parsed)
    {
      this->In.clear();
      this->In.seekg(afterWord);
      return;
    }
    if (used != size)
    {
      this->Refuse(what + ": its cells hold " + std::to_string(used) + " numbers");
    }
  }
  if (cells)
  {
    this->CellsDeclared = n;
  }
}

/**
 * Version 5's "CELLS n size" is followed by "OFFSETS type" with n values and
 * "CONNECTIVITY type" with size ids (ASCII, or big-endian vtktypeint64 or
 * vtktypeint32). They are read here only to find each cell's ids for
 * FaceStreams; offsets that do not rise within the connectivity are
 * refused. Anything else is left to the reader.
 */
void LegacyScan::Version5Cells(long long n, long long size)
{
  const auto readArray = [&](const char* name, long long count, std::vector<long long>& values) {
    std::string word, type;
    if (!this->Word(word) || vtksys::SystemTools::LowerCase(word) != name || !this->Word(type))
    {
      return false;
    }
    type = vtksys::SystemTools::LowerCase(type);
    values.resize(static_cast<std::size_t>(count));
    if (!this->Binary)
    {
      for (long long& v : values)
      {
        if (!(this->In >> v))
        {
          return false;
        }
      }
      return true;
    }
    const int bytes = type == "vtktypeint64" ? 8 : type == "vtktypeint32" || type == "int" ? 4 : 0;
    if (bytes == 0)
    {
      return false;
    }
    std::vector<unsigned char> raw;
    if (!this->RawBytes(static_cast<std::size_t>(count) * bytes, raw))
    {
      return false;
    }
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      values[i] = BigEndian(&raw[i * bytes], bytes);
    }
    return true;
  };
  std::vector<long long> offsets, connectivity;
  if (!readArray("offsets", n, offsets) || !readArray("connectivity", size, connectivity))
  {
    this->In.clear();
    return; // the reader reports what it cannot read
  }
  for (std::size_t c = 0; c + 1 < offsets.size(); ++c)
  {
    if (offsets[c] < 0 || offsets[c] > offsets[c + 1] || offsets[c + 1] > size)
    {
      this->Refuse("CELLS " + std::to_string(n) + " " + std::to_string(size) + ": OFFSETS " +
        std::to_string(offsets[c]) + " " + std::to_string(offsets[c + 1]) +
        " do not rise within the CONNECTIVITY's " + std::to_string(size) + " ids");
    }
    this->FaceStreams[c] = FaceStreamFits(std::vector<long long>(
      connectivity.begin() + offsets[c], connectivity.begin() + offsets[c + 1]));
  }
}

/**
 * CELL_TYPES' n types (ASCII, or big-endian 4-byte ints): each polyhedron
 * (VTK_POLYHEDRON, 42) must be a face stream its ids hold (FaceStreamFits).
 */
void LegacyScan::CellTypes(long long n)
{
  constexpr long long polyhedron = 42; // VTK_POLYHEDRON
  std::vector<unsigned char> raw;
  if (this->Binary)
  {
    if (!this->RawBytes(static_cast<std::size_t>(n) * 4, raw))
    {
      return; // a short file: the reader says so
    }
  }
  for (long long c = 0; c < n; ++c)
  {
    long long type = 0;
    if (this->Binary)
    {
      type = BigEndian(&raw[static_cast<std::size_t>(c) * 4], 4);
    }
    else if (!(this->In >> type))
    {
      this->In.clear();
      return;
    }
    if (type == polyhedron &&
      (c >= static_cast<long long>(this->FaceStreams.size()) ||
        !this->FaceStreams[static_cast<std::size_t>(c)]))
    {
      this->Refuse("cell " + std::to_string(c) +
        " is a polyhedron (type 42) whose ids are not a face stream (faces, then each "
        "face's count and ids) that fits them");
    }
  }
}

/// A tag's attributes, name="value" or name='value'.
std::map<std::string, std::string> Attributes(const std::string& tag)
{
  std::map<std::string, std::string> attributes;
  std::size_t i = 0;
  while (true)
  {
    const std::size_t eq = tag.find('=', i);
    if (eq == std::string::npos)
    {
      break;
    }
    std::size_t nameEnd = eq;
    while (nameEnd > i && std::isspace(static_cast<unsigned char>(tag[nameEnd - 1])))
    {
      --nameEnd;
    }
    std::size_t nameStart = nameEnd;
    while (nameStart > i && !std::isspace(static_cast<unsigned char>(tag[nameStart - 1])))
    {
      --nameStart;
    }
    std::size_t quote = tag.find_first_not_of(" \t\r\n", eq + 1);
    if (quote == std::string::npos || (tag[quote] != '"' && tag[quote] != '\''))
    {
      break;
    }
    const std::size_t close = tag.find(tag[quote], quote + 1);
    if (close == std::string::npos)
    {
      break;
    }
    attributes[tag.substr(nameStart, nameEnd - nameStart)] = tag.substr(quote + 1, close - quote - 1);
    i = close + 1;
  }
  return attributes;
}

long long Integer(const std::map<std::string, std::string>& attributes, const char* name,
  long long otherwise = 0)
{
  const auto it = attributes.find(name);
  if (it == attributes.end())
  {
    return otherwise;
  }
  const long long value = std::strtoll(it->second.c_str(), nullptr, 10);
  return value < 0 ? 0 : value;
}

/// Points and cells of an Extent="x0 x1 y0 y1 z0 z1".
void ExtentCounts(const std::string& extent, long long& points, long long& cells)
{
  long long e[6] = { 0, 0, 0, 0, 0, 0 };
  const char* s = extent.c_str();
  for (long long& v : e)
  {
    char* end = nullptr;
    v = std::strtoll(s, &end, 10);
    s = end;
  }
  points = 1;
  cells = 1;
  for (int axis = 0; axis < 3; ++axis)
  {
    const long long lo = e[2 * axis], hi = e[2 * axis + 1];
    // hi - lo + 1 in unsigned arithmetic, which cannot overflow here.
    const unsigned long long span =
      hi < lo ? 0 : static_cast<unsigned long long>(hi) - static_cast<unsigned long long>(lo);
    const long long count = hi < lo ? 0
      : span >= static_cast<unsigned long long>(Unbounded) ? Unbounded
                                                           : static_cast<long long>(span) + 1;
    points = Product(points, count);
    cells = Product(cells, std::max(count - 1, 1LL));
  }
}

/// The integers of an ASCII array's text, up to the first that does not parse.
std::vector<long long> Numbers(const std::string& text)
{
  std::vector<long long> values;
  const char* s = text.c_str();
  for (char* end = nullptr;; s = end)
  {
    const long long value = std::strtoll(s, &end, 10);
    if (end == s)
    {
      break;
    }
    values.push_back(value);
  }
  return values;
}

/**
 * A Piece's polyhedra (ASCII faces and faceoffsets), as
 * vtkXMLUnstructuredDataReader::ReadFaceArray reads them: it reads as many
 * faces as the last face offset that is not -1, then walks them from their
 * start, for each cell whose face offset is not -1, by the cell's face count
 * and each face's point count, with no bound (and adds the piece's first
 * point id to the ids it passes, writing past the array for a later piece).
 * A face count of 6 x 10^8 segfaulted ptrender. The walk must stay within
 * the faces read; arrays too short are the reader's own error.
 */
void CheckXMLFaces(const std::string& path, const std::vector<long long>& faces,
  const std::vector<long long>& faceOffsets, long long numberOfCells)
{
  if (numberOfCells <= 0 || static_cast<long long>(faceOffsets.size()) < numberOfCells)
  {
    return;
  }
  long long read = -1;
  for (long long cell = numberOfCells - 1; cell >= 0 && read < 0; --cell)
  {
    read = std::max(read, faceOffsets[static_cast<std::size_t>(cell)]);
  }
  if (read <= 0 || read > static_cast<long long>(faces.size()))
  {
    return;
  }
  const std::size_t length = static_cast<std::size_t>(read);
  std::size_t at = 0;
  for (std::size_t cell = 0; cell < static_cast<std::size_t>(numberOfCells); ++cell)
  {
    if (faceOffsets[cell] < 0)
    {
      continue;
    }
    const std::size_t start = at;
    bool fits = at < length && faces[at] >= 0;
    const long long faceCount = fits ? faces[at] : 0;
    ++at;
    for (long long face = 0; fits && face < faceCount; ++face)
    {
      fits = at < length && faces[at] >= 0 &&
        static_cast<unsigned long long>(faces[at]) <= length - at - 1;
      at += fits ? 1 + static_cast<std::size_t>(faces[at]) : 0;
    }
    if (!fits)
    {
      throw Error(2, path + ": cell " + std::to_string(cell) + " is a polyhedron whose faces (from " +
          std::to_string(start) + ") run past the " + std::to_string(length) +
          " values its faceoffsets say the faces array holds");
    }
  }
}

/**
 * The files a parallel (.pvtu and the like: a Piece's Source) or composite
 * (.vtm and the like: a DataSet's file) VTK XML file names, relative to its
 * folder as VTK resolves them; only regular files (the reader reports the
 * others).
 */
class ReferencedFiles
{
public:
  explicit ReferencedFiles(const std::string& path)
    : Folder(vtksys::SystemTools::GetFilenamePath(path))
  {
  }

  /// Keeps the file a tag names, if the file's type names files so.
  void Add(const std::string& fileType, const std::string& tagName,
    const std::map<std::string, std::string>& attributes)
  {
    const bool parallel = !fileType.empty() && fileType[0] == 'P';
    const bool composite = fileType.find("Multi") != std::string::npos ||
      fileType.find("Partitioned") != std::string::npos;
    const char* key = parallel && tagName == "Piece" ? "Source"
      : composite && tagName == "DataSet"            ? "file"
                                                     : nullptr;
    const auto it = key ? attributes.find(key) : attributes.end();
    if (it == attributes.end() || it->second.empty())
    {
      return;
    }
    const std::string file = vtksys::SystemTools::FileIsFullPath(it->second)
      ? it->second
      : vtksys::SystemTools::CollapseFullPath(it->second, this->Folder);
    struct stat info;
    if (stat(file.c_str(), &info) == 0 && S_ISREG(info.st_mode))
    {
      this->Files.insert(file);
    }
  }

  std::set<std::string> Files;

private:
  std::string Folder;
};

void CheckXMLFile(const std::string& path, int depth);

/// Each named file checked as ReadDataSet would read it, four levels deep at most.
void CheckReferencedFiles(const ReferencedFiles& referenced, int depth)
{
  for (const std::string& file : referenced.Files)
  {
    if (vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(file)) ==
      ".vtk")
    {
      LegacyScan(file).Run();
    }
    else if (depth < 4)
    {
      CheckXMLFile(file, depth + 1);
    }
  }
}

void CheckXMLFile(const std::string& path, int depth)
{
  std::ifstream in(path, std::ios::binary);
  ReferencedFiles referenced(path);
  std::string fileType;
  const long long fileBytes = FileBytes(path);
  std::streambuf* buffer = in.rdbuf();
  long long limit = Product(8, fileBytes);
  long long points = 0, cells = 0;
  std::string section, tag;
  // An ASCII array whose values are checked: its name and text.
  std::string collecting, text;
  std::vector<long long> faces, faceOffsets;
  bool haveFaces = false, haveFaceOffsets = false;
  const auto check = [&](const std::string& what, long long elements) {
    Bound(path, what, elements, limit, fileBytes);
  };
  for (int c = buffer->sbumpc(); c != std::char_traits<char>::eof(); c = buffer->sbumpc())
  {
    if (c != '<')
    {
      if (!collecting.empty())
      {
        text.push_back(static_cast<char>(c));
      }
      continue;
    }
    if (!collecting.empty())
    {
      const std::vector<long long> values = Numbers(text);
      if (collecting == "offsets")
      {
        // The reader allocates connectivity for the last offset: bound them all.
        for (const long long value : values)
        {
          check("offset " + std::to_string(value), value);
        }
      }
      else if (collecting == "faces")
      {
        faces = values;
        haveFaces = true;
      }
      else
      {
        faceOffsets = values;
        haveFaceOffsets = true;
      }
      if (haveFaces && haveFaceOffsets)
      {
        CheckXMLFaces(path, faces, faceOffsets, cells);
        haveFaces = haveFaceOffsets = false;
      }
      collecting.clear();
      text.clear();
    }
    tag.clear();
    for (c = buffer->sbumpc(); c != std::char_traits<char>::eof() && c != '>'; c = buffer->sbumpc())
    {
      if (tag.size() > (1 << 20))
      {
        return; // not a tag of VTK's: the reader fails on it
      }
      tag.push_back(static_cast<char>(c));
    }
    if (tag.empty() || tag[0] == '?' || tag[0] == '!' || tag[0] == '/')
    {
      continue;
    }
    const std::size_t nameEnd = tag.find_first_of(" \t\r\n/");
    const std::string name = tag.substr(0, nameEnd);
    const bool selfClosing = tag.back() == '/';
    const auto attributes = Attributes(nameEnd == std::string::npos ? "" : tag.substr(nameEnd));
    if (name == "AppendedData")
    {
      break; // raw bytes follow
    }
    if (name == "VTKFile" && attributes.count("type"))
    {
      fileType = attributes.at("type");
    }
    referenced.Add(fileType, name, attributes);
    if (name == "VTKFile" && attributes.count("compressor"))
    {
      limit = Product(1LL << 15, fileBytes);
    }
    if (attributes.count("WholeExtent"))
    {
      long long p = 0, q = 0;
      ExtentCounts(attributes.at("WholeExtent"), p, q);
      check(name + " WholeExtent " + attributes.at("WholeExtent"), p);
    }
    if (name == "Piece")
    {
      points = Integer(attributes, "NumberOfPoints");
      cells = 0;
      haveFaces = haveFaceOffsets = false;
      for (const char* kind :
        { "NumberOfCells", "NumberOfVerts", "NumberOfLines", "NumberOfStrips", "NumberOfPolys" })
      {
        const long long n = Integer(attributes, kind);
        check(std::string("Piece ") + kind + " " + std::to_string(n), n);
        cells = std::max(cells, n);
      }
      check("Piece NumberOfPoints " + std::to_string(points), points);
      if (attributes.count("Extent"))
      {
        ExtentCounts(attributes.at("Extent"), points, cells);
        check("Piece Extent " + attributes.at("Extent"), points);
      }
    }
    else if (name == "DataArray" || name == "Array")
    {
      const long long components = Integer(attributes, "NumberOfComponents", 1);
      const auto arrayName = attributes.count("Name") ? attributes.at("Name") : std::string();
      const std::string what = "DataArray" + (arrayName.empty() ? "" : " '" + arrayName + "'");
      long long tuples = 0;
      if (attributes.count("NumberOfTuples"))
      {
        tuples = Integer(attributes, "NumberOfTuples");
      }
      else if (section == "PointData" || section == "Points" || section == "Coordinates")
      {
        tuples = points;
      }
      else if (section == "CellData" || arrayName == "offsets" || arrayName == "types")
      {
        tuples = cells;
      }
      check(what + " NumberOfComponents " + std::to_string(components), components);
      check(what + " of " + std::to_string(components) + " x " + std::to_string(tuples),
        Product(components, tuples));
      // VTK reads an array's text as ASCII unless its format is "binary", or
      // "appended" with an offset (any other format too).
      const std::string format = attributes.count("format") ? attributes.at("format") : "";
      const bool ascii =
        format != "binary" && !(format == "appended" && attributes.count("offset"));
      if (!selfClosing && ascii &&
        (arrayName == "offsets" ||
          (section == "Cells" && (arrayName == "faces" || arrayName == "faceoffsets"))))
      {
        collecting = arrayName;
      }
    }
    else if (!selfClosing &&
      (name == "PointData" || name == "CellData" || name == "Points" || name == "Cells" ||
        name == "Verts" || name == "Lines" || name == "Strips" || name == "Polys" ||
        name == "FieldData" || name == "Coordinates"))
    {
      section = name;
    }
  }
  CheckReferencedFiles(referenced, depth);
}
}

void CheckLegacyDeclaredSizes(const std::string& path)
{
  LegacyScan(path).Run();
}

void CheckXMLDeclaredSizes(const std::string& path)
{
  CheckXMLFile(path, 0);
}
}
