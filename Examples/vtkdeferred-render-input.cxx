// vtkdeferred-render's input: formats, readers, time steps (see the header).
#include "vtkdeferred-render-input.h"

#include "vtkBYUReader.h"
#include "vtkCompositeDataGeometryFilter.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDEMReader.h"
#include "vtkDataSet.h"
#include "vtkDataSetReader.h"
#include "vtkGLTFReader.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLogger.h"
#include "vtkMapper.h"
#include "vtkMath.h"
#include "vtkMetaImageReader.h"
#include "vtkMolecule.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNrrdReader.h"
#include "vtkOBJReader.h"
#include "vtkPDBReader.h"
#include "vtkPLYReader.h"
#include "vtkPTSReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSLCReader.h"
#include "vtkSTLReader.h"
#include "vtkTIFFReader.h"
#include "vtkSimplePointsReader.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLRectilinearGridReader.h"
#include "vtkXMLStructuredGridReader.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUtilities.h"
#include "vtkXYZMolReader2.h"
// The readers of VTK modules a build may lack (Examples/CMakeLists.txt
// says which it has): the only place that asks.
#if VTKDEFERRED_RENDER_HAVE_IOMINC
#include "vtkMNIObjectReader.h"
#endif
#if VTKDEFERRED_RENDER_HAVE_IOEXODUS
#include "vtkExodusIIReader.h"
#endif
#if VTKDEFERRED_RENDER_HAVE_IOENSIGHT
#include "vtkGenericEnSightReader.h"
#endif
#if VTKDEFERRED_RENDER_HAVE_IOHDF
#include "vtkHDFReader.h"
#endif
#if VTKDEFERRED_RENDER_HAVE_IOIMPORT
#include "vtk3DSImporter.h"
#include "vtkActorCollection.h"
#include "vtkGLTFImporter.h"
#include "vtkOBJImporter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVRMLImporter.h"
#endif

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

namespace vtkdeferred_render
{
FILE* Messages = nullptr;
std::string Doing = "its work";

void Fail(const std::string& message)
{
  std::fprintf(Messages ? Messages : stderr, "vtkdeferred-render: %s\n", message.c_str());
  std::fflush(nullptr);
  std::_Exit(2);
}

void Progress(const std::string& what)
{
  Doing = what;
  if (Messages)
  {
    std::fprintf(Messages, "doing: %s\n", what.c_str());
    std::fflush(Messages);
  }
}

std::string Number(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

std::string Extension(const std::string& path)
{
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return "";
  }
  std::string extension = path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// VTK's output window while a Quiet lives: keeps the first complaint.
class MessageCatcher : public vtkOutputWindow
{
public:
  static MessageCatcher* New()
  {
    auto* catcher = new MessageCatcher;
    catcher->InitializeObjectBase();
    return catcher;
  }
  vtkTypeMacro(MessageCatcher, vtkOutputWindow);
  void DisplayErrorText(const char* text) override { this->Keep(text); }
  void DisplayWarningText(const char* text) override { this->Keep(text); }
  void DisplayGenericWarningText(const char* text) override { this->Keep(text); }
  void DisplayText(const char*) override {}
  void DisplayDebugText(const char*) override {}
  std::string First;

private:
  void Keep(const char* text)
  {
    // An information key of a module this program does not link (an
    // Exodus key kept in a .vtu's field data): metadata, not damage.
    if (!this->First.empty() || !text || std::strstr(text, "Could not locate key"))
    {
      return;
    }
    // "ERROR: In file.cxx, line N\nvtkReader (0x...): message\n\n": the message.
    std::string message(text);
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    {
      message.pop_back();
    }
    const size_t line = message.rfind('\n');
    message = line == std::string::npos ? message : message.substr(line + 1);
    const size_t colon = message.find("): ");
    this->First = colon == std::string::npos ? message : message.substr(colon + 3);
    // Readers quote the bytes they choked on: one printable line.
    for (char& c : this->First)
    {
      c = (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) ? '?' : c;
    }
    if (this->First.size() > 200)
    {
      this->First = this->First.substr(0, 200) + "...";
    }
    if (this->First.empty())
    {
      this->First = "(no message)";
    }
  }
};

Quiet::Quiet()
  : Catcher(vtkSmartPointer<MessageCatcher>::New())
  , Previous(vtkOutputWindow::GetInstance())
  , Verbosity(vtkLogger::GetCurrentVerbosityCutoff())
{
  vtkOutputWindow::SetInstance(this->Catcher);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF); // VTK's logger prints them too
}

Quiet::~Quiet()
{
  vtkLogger::SetStderrVerbosity(static_cast<vtkLogger::Verbosity>(this->Verbosity));
  vtkOutputWindow::SetInstance(this->Previous);
}

const std::string& Quiet::GetFirstComplaint() const
{
  return this->Catcher->First;
}

namespace
{
// Formats that declare their size in their header, cut short, are read
// by VTK without a complaint: what is missing is told here (exit 2).
// Binary STL: 84 bytes and 50 a triangle; PLY: the elements its header
// declares; DEM: whole records of 1024 bytes. Text formats that declare no
// size (OBJ, PDB, ASCII STL) can lose lines at their end without a trace.
void CheckDeclaredSize(
  const std::string& path, const std::string& extension, long long size, vtkDataSet* data)
{
  std::ifstream file(path, std::ios::binary);
  if (extension == ".stl" && !data)
  {
    char header[84] = {};
    file.read(header, sizeof(header));
    const bool text = std::string(header, header + 5) == "solid" &&
      std::all_of(
        header, header + 80, [](char c) { return c == 0 || std::isprint(c) || std::isspace(c); });
    if (!text && file.gcount() == 84)
    {
      unsigned char count[4];
      std::copy(header + 80, header + 84, count);
      const long long triangles =
        count[0] | (count[1] << 8) | (count[2] << 16) | (static_cast<long long>(count[3]) << 24);
      const long long expected = 84 + 50 * triangles;
      if (size < expected)
      {
        Fail(path + " is cut short: its header declares " + std::to_string(triangles) +
          " triangles (" + std::to_string(expected) + " bytes), the file has " +
          std::to_string(size) + " bytes");
      }
    }
  }
  else if (extension == ".ply" && data)
  {
    // The header: its format, and each element's count and record (fixed
    // properties in bytes; a list, such as a face's vertices, counts the
    // size of its count only: a lower bound).
    std::string line, format;
    std::vector<std::pair<std::string, long long>> elements;
    std::vector<long long> recordBytes;
    bool ended = false;
    const auto bytesOf = [](const std::string& type) -> long long
    {
      if (type == "char" || type == "uchar" || type == "int8" || type == "uint8")
      {
        return 1;
      }
      if (type == "short" || type == "ushort" || type == "int16" || type == "uint16")
      {
        return 2;
      }
      return type == "double" || type == "float64" ? 8 : 4;
    };
    while (!ended && std::getline(file, line))
    {
      ended = line.compare(0, 10, "end_header") == 0;
      std::istringstream words(line);
      std::string keyword, first, second;
      words >> keyword >> first >> second;
      if (keyword == "format")
      {
        format = first;
      }
      else if (keyword == "element")
      {
        elements.emplace_back(first, std::atoll(second.c_str()));
        recordBytes.push_back(0);
      }
      else if (keyword == "property" && !recordBytes.empty())
      {
        recordBytes.back() += bytesOf(first == "list" ? second : first);
      }
    }
    if (!ended)
    {
      Fail(path + " is cut short: its header has no end_header");
    }
    long long records = 0, leastBytes = 0;
    for (size_t e = 0; e < elements.size(); ++e)
    {
      records += elements[e].second;
      leastBytes += elements[e].second * recordBytes[e];
    }
    if (format == "ascii")
    {
      long long lines = 0;
      while (lines < records && std::getline(file, line))
      {
        lines += line.find_first_not_of(" \t\r") != std::string::npos ? 1 : 0;
      }
      if (lines < records)
      {
        Fail(path + " is cut short: its header declares " + std::to_string(records) +
          " records, the file has " + std::to_string(lines));
      }
    }
    else if (size - static_cast<long long>(file.tellg()) < leastBytes)
    {
      Fail(path + " is cut short: its header declares at least " + std::to_string(leastBytes) +
        " bytes of data, the file has " +
        std::to_string(size - static_cast<long long>(file.tellg())));
    }
  }
  else if (extension == ".stl" && data)
  {
    // An ASCII STL ends with its endsolid line.
    char start[5] = {};
    file.read(start, 5);
    if (std::string(start, start + 5) == "solid" && size > 5)
    {
      const long long tail = std::min<long long>(size, 256);
      std::string end(static_cast<size_t>(tail), ' ');
      file.clear();
      file.seekg(size - tail);
      file.read(&end[0], tail);
      const bool text = std::all_of(end.begin(), end.end(),
        [](char c) { return std::isprint(static_cast<unsigned char>(c)) || std::isspace(c); });
      if (text && end.find("endsolid") == std::string::npos)
      {
        Fail(path + " is cut short: an ASCII STL ends with endsolid, this one does not");
      }
    }
  }
  else if (extension == ".vtk" && data)
  {
    // An ASCII legacy file: the numbers its sections declare, at least
    // (points 3 a point, cells their size, cell types and attributes one or
    // more a tuple), against the numbers it holds.
    std::string line;
    for (int k = 0; k < 3 && std::getline(file, line); ++k)
    {
    }
    if (line.compare(0, 5, "ASCII") == 0)
    {
      long long declared = 0, numbers = 0, tuples = 0;
      std::string word;
      while (file >> word)
      {
        const char c = word[0];
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.')
        {
          ++numbers;
          continue;
        }
        long long a = 0, b = 0;
        if (word == "POINTS" && file >> a >> word)
        {
          declared += 3 * a;
        }
        else if ((word == "CELLS" || word == "POLYGONS" || word == "LINES" || word == "VERTICES" ||
                   word == "TRIANGLE_STRIPS") &&
          file >> a >> b)
        {
          declared += b;
        }
        else if (word == "CELL_TYPES" && file >> a)
        {
          declared += a;
        }
        else if ((word == "POINT_DATA" || word == "CELL_DATA") && file >> a)
        {
          tuples = a;
        }
        else if (word == "SCALARS" || word == "VECTORS" || word == "NORMALS")
        {
          std::string name, type, rest;
          file >> name >> type;
          std::getline(file, rest);
          const long long components =
            word == "SCALARS" ? std::max(1LL, std::atoll(rest.c_str())) : 3;
          declared += components * tuples;
        }
      }
      if (numbers < declared)
      {
        Fail(path + " is cut short: its sections declare at least " + std::to_string(declared) +
          " numbers, the file holds " + std::to_string(numbers));
      }
    }
  }
  else if (extension == ".dem" && (size < 1024 || size % 1024 != 0))
  {
    Fail(path +
      " is cut short: an elevation model is whole records of 1024 bytes, the file "
      "has " +
      std::to_string(size) + " bytes");
  }
}

// An MNI object file (BIC's surface format, also .obj) starts with its
// object class: an upper-case letter (P polygons, L lines...) and numbers
// when ASCII, a lower-case one and binary data when binary. Wavefront files
// start with lower-case keywords and text (v, vn, f, o, g, #, mtllib...).
bool IsMNIObject(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  char head[12] = {};
  file.read(head, sizeof(head));
  const std::streamsize n = file.gcount();
  if (n < 2)
  {
    return false;
  }
  if (std::strchr("PLMFXQTV", head[0]) && head[0] && (head[1] == ' ' || head[1] == '\t'))
  {
    return true;
  }
  if (!std::strchr("plmfxqtv", head[0]) || !head[0])
  {
    return false;
  }
  for (std::streamsize k = 1; k < n; ++k)
  {
    const unsigned char c = static_cast<unsigned char>(head[k]);
    if (!std::isprint(c) && !std::isspace(c))
    {
      return true; // binary data after the class letter
    }
  }
  return false;
}

// The first `n` bytes of a file.
std::string Head(const std::string& path, size_t n)
{
  std::ifstream file(path, std::ios::binary);
  std::string head(n, '\0');
  file.read(&head[0], static_cast<std::streamsize>(n));
  head.resize(static_cast<size_t>(std::max<std::streamsize>(file.gcount(), 0)));
  return head;
}

// NetCDF (classic or 64-bit) or HDF5: an Exodus file, whatever its extension.
bool IsNetCDF(const std::string& path)
{
  const std::string head = Head(path, 8);
  return head.compare(0, 3, "CDF") == 0 || head == std::string("\x89HDF\r\n\x1a\n", 8);
}

// An XYZ molecule: its first line is the number of atoms (a point cloud's
// .xyz starts with coordinates).
bool IsXYZMolecule(const std::string& path)
{
  std::ifstream file(path);
  std::string line;
  std::getline(file, line);
  std::istringstream words(line);
  long long atoms = 0;
  std::string rest;
  return static_cast<bool>(words >> atoms) && !(words >> rest) && atoms > 0;
}

// The bytes a netCDF classic or 64-bit-offset file (Exodus) declares in its
// header: its variables' data reach begin + size (record variables: every
// record), so a shorter file is cut. -1 when the header is not understood
// (HDF5-based netCDF-4, streaming record counts), -2 when the header itself
// is cut.
long long NetCDFDeclaredBytes(const std::string& path, long long size)
{
  std::ifstream file(path, std::ios::binary);
  char magic[4] = {};
  file.read(magic, 4);
  if (std::string(magic, 3) != "CDF" || (magic[3] != 1 && magic[3] != 2))
  {
    return -1;
  }
  const bool wide = magic[3] == 2;
  bool ok = true;
  auto word = [&]() -> long long
  {
    unsigned char b[4] = {};
    file.read(reinterpret_cast<char*>(b), 4);
    ok = ok && file.gcount() == 4;
    return (static_cast<long long>(b[0]) << 24) | (b[1] << 16) | (b[2] << 8) | b[3];
  };
  auto skip = [&](long long bytes)
  {
    ok = ok && bytes >= 0 && bytes <= size;
    if (ok)
    {
      file.seekg(bytes, std::ios::cur);
      ok = static_cast<bool>(file);
    }
  };
  auto padded = [](long long n) { return (n + 3) / 4 * 4; };
  auto name = [&]() { skip(padded(word())); };
  const long long typeBytes[7] = { 0, 1, 1, 2, 4, 4, 8 };
  auto attributes = [&]()
  {
    const long long tag = word();
    const long long count = word();
    for (long long a = 0; ok && tag == 0x0C && a < count; ++a)
    {
      name();
      const long long type = word();
      const long long n = word();
      ok = ok && type >= 1 && type <= 6;
      skip(ok ? padded(n * typeBytes[type]) : 0);
    }
  };
  const long long records = word();
  if (records == 0xFFFFFFFFLL)
  {
    return -1;
  }
  // Dimensions: the record dimension is the one of length 0.
  std::vector<long long> lengths;
  if (word() == 0x0A)
  {
    const long long count = word();
    for (long long d = 0; ok && d < count && d < 100000; ++d)
    {
      name();
      lengths.push_back(word());
    }
  }
  else
  {
    word();
  }
  attributes();
  long long needed = 0, recordBytes = 0, firstRecord = -1;
  std::vector<std::pair<long long, long long>> recordVariables; // (begin, size)
  if (ok && word() == 0x0B)
  {
    const long long count = word();
    for (long long v = 0; ok && v < count && v < 100000; ++v)
    {
      name();
      const long long dimensions = word();
      long long first = -1;
      for (long long d = 0; ok && d < dimensions && d < 1024; ++d)
      {
        const long long id = word();
        first = d == 0 ? id : first;
      }
      attributes();
      word(); // its type
      const long long bytes = word();
      long long begin = word();
      if (wide)
      {
        const long long low = word();
        ok = ok && begin < (1LL << 30); // (an offset past 2^62 bytes: not a file)
        begin = (begin << 32) | low;
      }
      const bool record = first >= 0 && first < static_cast<long long>(lengths.size()) &&
        lengths[static_cast<size_t>(first)] == 0;
      if (record)
      {
        recordBytes += bytes;
        recordVariables.emplace_back(begin, bytes);
        firstRecord = firstRecord < 0 ? begin : std::min(firstRecord, begin);
      }
      else
      {
        needed = std::max(needed, begin + bytes);
      }
    }
  }
  if (!ok)
  {
    return -2; // the header itself is cut
  }
  // In double: a damaged header's products do not overflow. One record
  // variable's records are not padded: up to 3 bytes a record less.
  double bytes = static_cast<double>(needed);
  for (const auto& variable : recordVariables)
  {
    const bool alone = recordVariables.size() == 1;
    const long long unpadded = std::max(0LL, variable.second - 3);
    const double stride = static_cast<double>(alone ? unpadded : recordBytes);
    const double last = static_cast<double>(alone ? unpadded : variable.second);
    if (records > 0)
    {
      bytes = std::max(bytes, static_cast<double>(variable.first) + (records - 1) * stride + last);
    }
  }
  return bytes > 9e18 ? std::numeric_limits<long long>::max() : static_cast<long long>(bytes);
}

// The "key = value" lines of a MetaImage header, up to its data.
std::map<std::string, std::string> MetaImageHeader(std::ifstream& file)
{
  std::map<std::string, std::string> header;
  std::string line;
  while (std::getline(file, line))
  {
    const size_t equals = line.find('=');
    if (equals == std::string::npos)
    {
      break;
    }
    auto trim = [](std::string text)
    {
      const size_t first = text.find_first_not_of(" \t\r");
      const size_t last = text.find_last_not_of(" \t\r");
      return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
    };
    const std::string key = trim(line.substr(0, equals));
    header[key] = trim(line.substr(equals + 1));
    if (key == "ElementDataFile")
    {
      break; // the data follow
    }
  }
  return header;
}

// The product of the numbers in `text` ("20 20 20"), 0 when there are none.
long long Product(const std::string& text)
{
  std::istringstream numbers(text);
  long long product = 1, n = 0, count = 0;
  while (numbers >> n)
  {
    product = n > 0 && n < (1LL << 40) && product < (1LL << 40) ? product * n
      : n > 0                                                     ? (1LL << 60) // (saturated)
                                                                  : 0;
    ++count;
  }
  return count ? product : 0;
}

// Cut files of formats whose headers declare their size, seen before a
// reader meets them (some of VTK's readers loop for ever at an early end):
// netCDF (Exodus), MetaImage and NRRD with their data inside, Movie.BYU.
void CheckHeaderSizes(const std::string& path, const std::string& extension, long long size)
{
  std::ifstream file(path, std::ios::binary);
  if (IsNetCDF(path))
  {
    const long long needed = NetCDFDeclaredBytes(path, size);
    if (needed == -2)
    {
      Fail(path + " is cut short: its netCDF header ends early");
    }
    if (needed > size)
    {
      Fail(path + " is cut short: its netCDF header declares " + std::to_string(needed) +
        " bytes, the file has " + std::to_string(size));
    }
  }
  else if (extension == ".mha")
  {
    std::map<std::string, std::string> header = MetaImageHeader(file);
    // MetaIO's element sizes: MET_LONG is 4 bytes, MET_LONG_LONG 8.
    const std::string type = header["ElementType"];
    const long long bytes = type.find("CHAR") != std::string::npos ? 1
      : type.find("SHORT") != std::string::npos                    ? 2
      : type.find("DOUBLE") != std::string::npos || type.find("LONG_LONG") != std::string::npos
      ? 8
      : 4;
    const long long channels =
      std::max(1LL, std::atoll(header["ElementNumberOfChannels"].c_str()));
    auto yes = [](std::string flag)
    {
      std::transform(flag.begin(), flag.end(), flag.begin(),
        [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      return flag == "true" || flag == "1";
    };
    // Only raw binary data has a size to check (text and compressed do not).
    const bool raw = !yes(header["CompressedData"]) &&
      (header.count("BinaryData") == 0 || yes(header["BinaryData"]));
    if (header["ElementDataFile"] != "LOCAL" || header.count("DimSize") == 0)
    {
      if (header.count("ElementDataFile") == 0)
      {
        Fail(path + " is cut short: its MetaImage header has no ElementDataFile line");
      }
      return; // (its data in another file)
    }
    const double expected = static_cast<double>(Product(header["DimSize"])) * bytes * channels;
    const long long left = size - static_cast<long long>(file.tellg());
    if (raw && left < expected)
    {
      Fail(path + " is cut short: its header declares " + Number(expected) +
        " bytes of data, the file has " + std::to_string(left));
    }
  }
  else if (extension == ".nrrd")
  {
    // The header ends with an empty line; raw data follow it.
    std::string line, encoding = "raw", type, sizes;
    bool ended = false;
    while (std::getline(file, line))
    {
      if (line.empty() || line == "\r")
      {
        ended = true;
        break;
      }
      const size_t colon = line.find(": ");
      if (colon != std::string::npos)
      {
        const std::string key = line.substr(0, colon), value = line.substr(colon + 2);
        encoding = key == "encoding" ? value : encoding;
        type = key == "type" ? value : type;
        sizes = key == "sizes" ? value : sizes;
        if (key == "data file" || key == "datafile")
        {
          return; // (detached data)
        }
      }
    }
    if (!ended)
    {
      Fail(path + " is cut short: its NRRD header does not end (no empty line)");
    }
    // NRRD's type names (its specification's table): the size of each.
    long long bytes = 0;
    const std::vector<std::pair<long long, std::vector<std::string>>> types = {
      { 1, { "signed char", "int8", "int8_t", "uchar", "unsigned char", "uint8", "uint8_t" } },
      { 2, { "short", "short int", "signed short", "signed short int", "int16", "int16_t", "ushort",
             "unsigned short", "unsigned short int", "uint16", "uint16_t" } },
      { 4, { "int", "signed int", "int32", "int32_t", "uint", "unsigned int", "uint32", "uint32_t",
             "float" } },
      { 8, { "longlong", "long long", "long long int", "signed long long", "signed long long int",
             "int64", "int64_t", "ulonglong", "unsigned long long", "unsigned long long int",
             "uint64", "uint64_t", "double" } },
    };
    for (const auto& row : types)
    {
      bytes = std::find(row.second.begin(), row.second.end(), type) != row.second.end() ? row.first
                                                                                      : bytes;
    }
    const double expected = static_cast<double>(Product(sizes)) * bytes;
    const long long left = size - static_cast<long long>(file.tellg());
    if (encoding == "raw" && bytes > 0 && left < expected)
    {
      Fail(path + " is cut short: its header declares " + Number(expected) +
        " bytes of data, the file has " + std::to_string(left));
    }
  }
  else if (extension == ".g" || extension == ".byu")
  {
    // Movie.BYU: parts, vertices, polygons, connectivity entries; then the
    // parts' ranges, the coordinates and the connectivity, all numbers.
    long long parts = 0, vertices = 0, polygons = 0, entries = 0;
    if (!(file >> parts >> vertices >> polygons >> entries) || parts < 0 || vertices < 0 ||
      entries < 0)
    {
      Fail(path + " is corrupt: a Movie.BYU file starts with four counts");
    }
    // Numbers, as the reader's fscanf takes them: Fortran's E format runs
    // them together ("1.0E+00-2.0E+00").
    const double expected = 2.0 * parts + 3.0 * vertices + entries;
    double numbers = 0;
    std::string line;
    while (numbers < expected && std::getline(file, line))
    {
      const char* at = line.c_str();
      char* end = nullptr;
      for (std::strtod(at, &end); end != at; std::strtod(at, &end))
      {
        at = end;
        ++numbers;
      }
    }
    if (numbers < expected)
    {
      Fail(path + " is cut short: its header declares " + Number(expected) +
        " numbers, the file holds " + Number(numbers));
    }
  }
}

std::string Directory(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash == 0 ? 1 : slash);
}

std::string Beside(const std::string& path, const std::string& name)
{
  return !name.empty() && name[0] == '/' ? name : Directory(path) + "/" + name;
}

bool Exists(const std::string& path)
{
  struct stat status;
  return stat(path.c_str(), &status) == 0 && S_ISREG(status.st_mode);
}

// A Wavefront file's material library (its mtllib line), when it is there.
std::string MaterialLibrary(const std::string& path)
{
  std::ifstream file(path);
  std::string line;
  for (int k = 0; k < 100000 && std::getline(file, line); ++k)
  {
    if (line.compare(0, 7, "mtllib ") == 0)
    {
      std::string name = line.substr(7);
      while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back())))
      {
        name.pop_back();
      }
      const std::string library = Beside(path, name);
      return Exists(library) ? library : "";
    }
  }
  return "";
}

// A reader's complaint: the file is refused.
void Refuse(const std::string& path, const Quiet& quiet)
{
  if (!quiet.GetFirstComplaint().empty())
  {
    Fail(path + " is damaged or incomplete: VTK's reader says \"" + quiet.GetFirstComplaint() +
      "\"");
  }
}

// Composite data (blocks, an Exodus or EnSight file): the surfaces of its
// blocks as one poly data (with the arrays they have in common).
vtkSmartPointer<vtkDataObject> Flatten(vtkDataObject* data)
{
  if (!vtkCompositeDataSet::SafeDownCast(data))
  {
    return data;
  }
  vtkNew<vtkCompositeDataGeometryFilter> surfaces;
  surfaces->SetInputData(data);
  {
    Quiet quiet; // (blocks without cells: nothing to say)
    surfaces->Update();
  }
  vtkSmartPointer<vtkDataObject> flat = surfaces->GetOutput();
  return flat;
}

// Data a picture can be made of: points (atoms), and finite bounds.
void CheckSane(const std::string& path, const std::string& extension, long long size,
  vtkDataObject* data)
{
  vtkDataSet* dataset = vtkDataSet::SafeDownCast(data);
  vtkMolecule* atoms = vtkMolecule::SafeDownCast(data);
  bool sane = (atoms && atoms->GetNumberOfAtoms() > 0) ||
    (dataset && dataset->GetNumberOfPoints() > 0);
  if (sane && dataset)
  {
    double bounds[6];
    dataset->GetBounds(bounds);
    for (double b : bounds)
    {
      sane = sane && std::isfinite(b);
    }
  }
  if (sane && extension == ".dem")
  {
    // An elevation model starts with a 1024-byte header (its A record) and
    // is a grid of heights.
    vtkImageData* heights = vtkImageData::SafeDownCast(data);
    int dimensions[3] = { 0, 0, 0 };
    if (heights)
    {
      heights->GetDimensions(dimensions);
    }
    sane = size >= 1024 && dimensions[0] > 1 && dimensions[1] > 1 &&
      heights->GetPointData()->GetScalars();
  }
  if (!sane)
  {
    Fail(path + " is corrupt or holds no data (nothing could be read)");
  }
}

// A reader's time steps (TIME_STEPS of its output), ascending.
std::vector<double> TimeSteps(vtkAlgorithm* reader, int port)
{
  std::vector<double> times;
  vtkInformation* info = reader->GetOutputInformation(port);
  auto* key = vtkStreamingDemandDrivenPipeline::TIME_STEPS();
  if (info && info->Has(key))
  {
    const double* steps = info->Get(key);
    times.assign(steps, steps + info->Length(key));
  }
  times.erase(
    std::remove_if(times.begin(), times.end(), [](double t) { return !std::isfinite(t); }),
    times.end());
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

// The step of `times` that time `time` shows: the last at or before it
// (within a millionth of the steps' span: times written as float, or a
// frame's time summed up, land on their step).
double StepAt(const std::vector<double>& times, double time)
{
  const double span = times.back() - times.front();
  const double slack =
    std::max(1e-6 * span, 4 * std::numeric_limits<double>::epsilon() * std::fabs(time));
  auto next = std::upper_bound(times.begin(), times.end(), time + slack);
  return next == times.begin() ? times.front() : *(next - 1);
}

// A file read by a VTK algorithm (most formats): read at its first step,
// and ReadAt() for the others.
Input ReadWith(vtkSmartPointer<vtkAlgorithm> reader, const std::string& path, const char* what,
  int port, long long size)
{
  const std::string extension = Extension(path);
  // The sizes binary headers declare, checked before a reader meets them.
  CheckDeclaredSize(path, extension, size, nullptr);
  CheckHeaderSizes(path, extension, size);
  {
    Quiet quiet;
    reader->UpdateInformation();
    Refuse(path, quiet);
  }
  Input input;
  input.Path = path;
  input.Format = what;
  input.Times = TimeSteps(reader, port);
  const std::vector<double> times = input.Times;
  auto read = [reader, path, extension, size, port, times](bool timed, double time)
  {
    vtkSmartPointer<vtkDataObject> data;
    {
      Quiet quiet;
      if (timed)
      {
        reader->UpdateTimeStep(StepAt(times, time));
      }
      else
      {
        reader->Update();
      }
      data = reader->GetOutputDataObject(port);
      Refuse(path, quiet);
    }
    if (data)
    {
      auto copy = vtkSmartPointer<vtkDataObject>::Take(data->NewInstance());
      copy->ShallowCopy(data);
      data = Flatten(copy);
    }
    CheckSane(path, extension, size, data);
    CheckDeclaredSize(path, extension, size, vtkDataSet::SafeDownCast(data));
    return data;
  };
  input.Data = read(!times.empty(), times.empty() ? 0.0 : times.front());
  if (!times.empty())
  {
    input.ReadAt = [read](double time) { return read(true, time); };
  }
  return input;
}

#if VTKDEFERRED_RENDER_HAVE_IOIMPORT
// A scene read by one of VTK's importers: its actors (with their materials).
Input Import(vtkImporter* importer, const std::string& path, const char* what)
{
  vtkNew<vtkRenderWindow> window; // (never drawn: the importer's renderer's home)
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  importer->SetRenderWindow(window);
  {
    Quiet quiet;
    importer->Update();
    Refuse(path, quiet);
  }
  Input input;
  input.Path = path;
  input.Format = what;
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor())
  {
    vtkMapper* mapper = actor->GetMapper();
    if (!mapper)
    {
      continue;
    }
    {
      Quiet quiet;
      mapper->Update();
      Refuse(path, quiet);
    }
    vtkDataSet* data = mapper->GetInput();
    if (data && data->GetNumberOfPoints() > 0)
    {
      CheckSane(path, Extension(path), 0, data);
      input.Actors.emplace_back(actor);
    }
  }
  if (input.Actors.empty())
  {
    Fail(path + " is corrupt or holds no data (nothing could be read)");
  }
  importer->SetRenderWindow(nullptr);
  return input;
}
#endif

Input OpenPVD(const std::string& path);

// How a file of a format is read (`what`: the format, for messages).
using Opener = std::function<Input(const std::string& path, const char* what, long long size)>;

// One format: what the table prints, and how a file of it is read.
struct Format
{
  const char* Key;        // one per row (an extension names several when content decides)
  const char* Extensions; // as the usage lists them
  const char* What;
  const char* Reader;
  const char* Module;
  bool Available;
  Opener Open;
};

// A reader that needs its file name only (its output port `port`).
template <typename Reader>
Opener Simple(int port = 0)
{
  return [port](const std::string& path, const char* what, long long size)
  {
    auto reader = vtkSmartPointer<Reader>::New();
    reader->SetFileName(path.c_str());
    return ReadWith(reader, path, what, port, size);
  };
}

// The readers of the modules a VTK may lack: each opener empty, and its
// row unavailable, where the build has no such module.
#if VTKDEFERRED_RENDER_HAVE_IOIMPORT
// A scene read by one of VTK's importers, `setup` given it first.
template <typename Importer>
Opener Imported(std::function<void(Importer*, const std::string& path)> setup = nullptr)
{
  return [setup](const std::string& path, const char* what, long long)
  {
    vtkNew<Importer> importer;
    importer->SetFileName(path.c_str());
    if (setup)
    {
      setup(importer, path);
    }
    return Import(importer, path, what);
  };
}
constexpr bool HaveIOImport = true;
const Opener OpenOBJScene = Imported<vtkOBJImporter>(
  [](vtkOBJImporter* importer, const std::string& path)
  {
    importer->SetFileNameMTL(MaterialLibrary(path).c_str());
    importer->SetTexturePath(Directory(path).c_str());
  });
const Opener Open3DS = Imported<vtk3DSImporter>(
  [](vtk3DSImporter* importer, const std::string&) { importer->ComputeNormalsOn(); });
const Opener OpenVRML = Imported<vtkVRMLImporter>();
const Opener OpenGLTFScene = Imported<vtkGLTFImporter>();
#else
constexpr bool HaveIOImport = false;
const Opener OpenOBJScene, Open3DS, OpenVRML, OpenGLTFScene;
#endif
#if VTKDEFERRED_RENDER_HAVE_IOEXODUS
constexpr bool HaveIOExodus = true;
// Every block and every variable, its time steps.
const Opener OpenExodus = [](const std::string& path, const char* what, long long size)
{
  CheckHeaderSizes(path, Extension(path), size); // (before the reader opens it)
  auto reader = vtkSmartPointer<vtkExodusIIReader>::New();
  reader->SetFileName(path.c_str());
  {
    Quiet quiet;
    reader->UpdateInformation();
    Refuse(path, quiet);
  }
  for (int type : { vtkExodusIIReader::ELEM_BLOCK_ELEM_CONN, vtkExodusIIReader::NODAL,
         vtkExodusIIReader::ELEM_BLOCK, vtkExodusIIReader::GLOBAL })
  {
    reader->SetAllArrayStatus(type, 1);
  }
  return ReadWith(reader, path, what, 0, size);
};
#else
constexpr bool HaveIOExodus = false;
const Opener OpenExodus;
#endif
#if VTKDEFERRED_RENDER_HAVE_IOENSIGHT
constexpr bool HaveIOEnSight = true;
const Opener OpenEnSight = [](const std::string& path, const char* what, long long size)
{
  auto reader = vtkSmartPointer<vtkGenericEnSightReader>::New();
  reader->SetCaseFileName(path.c_str());
  return ReadWith(reader, path, what, 0, size);
};
#else
constexpr bool HaveIOEnSight = false;
const Opener OpenEnSight;
#endif
#if VTKDEFERRED_RENDER_HAVE_IOHDF
constexpr bool HaveIOHDF = true;
const Opener OpenHDF = Simple<vtkHDFReader>();
#else
constexpr bool HaveIOHDF = false;
const Opener OpenHDF;
#endif
#if VTKDEFERRED_RENDER_HAVE_IOMINC
constexpr bool HaveIOMINC = true;
const Opener OpenMNI = Simple<vtkMNIObjectReader>();
#else
constexpr bool HaveIOMINC = false;
const Opener OpenMNI;
#endif

const std::vector<Format>& Formats()
{
  static const std::vector<Format> formats = {
    { "vtp", ".vtp", "VTK XML poly data", "vtkXMLPolyDataReader", "IOXML", true,
      Simple<vtkXMLPolyDataReader>() },
    { "vtu", ".vtu", "VTK XML unstructured grid", "vtkXMLUnstructuredGridReader", "IOXML", true,
      Simple<vtkXMLUnstructuredGridReader>() },
    { "vts", ".vts", "VTK XML structured grid", "vtkXMLStructuredGridReader", "IOXML", true,
      Simple<vtkXMLStructuredGridReader>() },
    { "vtr", ".vtr", "VTK XML rectilinear grid", "vtkXMLRectilinearGridReader", "IOXML", true,
      Simple<vtkXMLRectilinearGridReader>() },
    { "vti", ".vti", "VTK XML image data", "vtkXMLImageDataReader", "IOXML", true,
      Simple<vtkXMLImageDataReader>() },
    { "vtm", ".vtm", "VTK XML multiblock data", "vtkXMLMultiBlockDataReader", "IOXML", true,
      Simple<vtkXMLMultiBlockDataReader>() },
    { "pvd", ".pvd", "ParaView data collection (time steps, parts)",
      "vtkXMLUtilities, then each file's", "IOXMLParser", true,
      [](const std::string& path, const char*, long long) { return OpenPVD(path); } },
    { "vtk", ".vtk", "VTK legacy data", "vtkDataSetReader", "IOLegacy", true,
      [](const std::string& path, const char* what, long long size)
      {
        auto reader = vtkSmartPointer<vtkDataSetReader>::New();
        reader->SetFileName(path.c_str());
        reader->ReadAllScalarsOn();
        reader->ReadAllVectorsOn();
        reader->ReadAllFieldsOn();
        return ReadWith(reader, path, what, 0, size);
      } },
    { "vtkhdf", ".vtkhdf .hdf", "VTK HDF", "vtkHDFReader", "IOHDF", HaveIOHDF, OpenHDF },
    { "stl", ".stl", "stereolithography", "vtkSTLReader", "IOGeometry", true,
      Simple<vtkSTLReader>() },
    { "ply", ".ply", "Stanford PLY", "vtkPLYReader", "IOPLY", true,
      Simple<vtkPLYReader>() },
    { "obj-scene", ".obj (with its .mtl)", "Wavefront OBJ with materials", "vtkOBJImporter",
      "IOImport", HaveIOImport, OpenOBJScene },
    { "obj", ".obj", "Wavefront OBJ", "vtkOBJReader", "IOGeometry", true,
      Simple<vtkOBJReader>() },
    { "mni", ".obj (MNI)", "MNI object", "vtkMNIObjectReader", "IOMINC", HaveIOMINC, OpenMNI },
    { "byu", ".g .byu", "Movie.BYU", "vtkBYUReader", "IOGeometry", true,
      Simple<vtkBYUReader>() },
    { "3ds", ".3ds", "3D Studio scene", "vtk3DSImporter", "IOImport", HaveIOImport, Open3DS },
    { "gltf-scene", ".gltf .glb", "glTF scene", "vtkGLTFImporter", "IOImport", HaveIOImport,
      OpenGLTFScene },
    { "vrml", ".wrl .vrml", "VRML scene", "vtkVRMLImporter", "IOImport", HaveIOImport, OpenVRML },
    { "gltf", ".gltf .glb (geometry)", "glTF geometry", "vtkGLTFReader", "IOGeometry", true,
      Simple<vtkGLTFReader>() },
    { "exodus", ".e .ex2 .exo .exii .g (netCDF)", "Exodus II (every block, time steps)",
      "vtkExodusIIReader", "IOExodus", HaveIOExodus, OpenExodus },
    { "ensight", ".case", "EnSight (time steps)", "vtkGenericEnSightReader", "IOEnSight",
      HaveIOEnSight, OpenEnSight },
    { "mha", ".mha .mhd", "MetaImage", "vtkMetaImageReader", "IOImage", true,
      Simple<vtkMetaImageReader>() },
    { "nrrd", ".nrrd .nhdr", "NRRD", "vtkNrrdReader", "IOImage", true,
      Simple<vtkNrrdReader>() },
    { "tiff", ".tif .tiff", "TIFF image (a stack: a volume)", "vtkTIFFReader", "IOImage", true,
      Simple<vtkTIFFReader>() },
    { "slc", ".slc", "SLC volume", "vtkSLCReader", "IOImage", true,
      Simple<vtkSLCReader>() },
    { "dem", ".dem", "USGS elevation model", "vtkDEMReader", "IOImage", true,
      Simple<vtkDEMReader>() },
    { "pdb", ".pdb", "Protein Data Bank molecule", "vtkPDBReader", "IOChemistry", true,
      Simple<vtkPDBReader>(1) },
    { "xyz-molecule", ".xyz (atoms)", "XYZ molecule", "vtkXYZMolReader2", "IOChemistry", true,
      Simple<vtkXYZMolReader2>() },
    { "xyz", ".xyz", "points, x y z a line", "vtkSimplePointsReader", "IOGeometry", true,
      Simple<vtkSimplePointsReader>() },
    { "pts", ".pts", "point cloud (x y z, intensity, colour)", "vtkPTSReader", "IOGeometry", true,
      Simple<vtkPTSReader>() },
  };
  return formats;
}

const Format* Find(const std::string& key)
{
  for (const Format& format : Formats())
  {
    if (key == format.Key)
    {
      return &format;
    }
  }
  return nullptr;
}

// The row that reads `path`: by its extension, and by its content where an
// extension names several formats. Null: an unknown extension.
const Format* Choose(const std::string& path)
{
  const std::string extension = Extension(path);
  if (extension == ".obj")
  {
    if (IsMNIObject(path))
    {
      return Find("mni");
    }
    // With its material library: the importer, where this build has it.
    const Format* scene = Find("obj-scene");
    return !MaterialLibrary(path).empty() && scene->Available ? scene : Find("obj");
  }
  if (extension == ".g")
  {
    return Find(IsNetCDF(path) ? "exodus" : "byu");
  }
  if (extension == ".xyz")
  {
    return Find(IsXYZMolecule(path) ? "xyz-molecule" : "xyz");
  }
  if (extension == ".gltf" || extension == ".glb")
  {
    const Format* scene = Find("gltf-scene");
    return scene->Available ? scene : Find("gltf");
  }
  for (const Format& format : Formats())
  {
    std::istringstream words(format.Extensions);
    std::string word;
    while (words >> word)
    {
      if (word == extension)
      {
        return &format;
      }
    }
  }
  return nullptr;
}

// .pvd nesting: a collection that names a collection is refused.
int CollectionDepth = 0;

// A ParaView data file: a collection of XML data files, each with its time
// step and part. A step's parts are read as blocks of one data set.
Input OpenPVD(const std::string& path)
{
  vtkSmartPointer<vtkXMLDataElement> root;
  {
    Quiet quiet;
    root = vtkSmartPointer<vtkXMLDataElement>::Take(
      vtkXMLUtilities::ReadElementFromFile(path.c_str()));
    Refuse(path, quiet);
  }
  vtkXMLDataElement* collection = root ? root->FindNestedElementWithName("Collection") : nullptr;
  if (!root || !root->GetName() || std::string(root->GetName()) != "VTKFile" || !collection)
  {
    Fail(path + " is corrupt: a .pvd is a VTKFile with a Collection, this one has none");
  }
  std::map<double, std::vector<std::string>> steps;
  bool timed = false;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* entry = collection->GetNestedElement(i);
    if (!entry->GetName() || std::string(entry->GetName()) != "DataSet")
    {
      continue;
    }
    const char* file = entry->GetAttribute("file");
    const char* step = entry->GetAttribute("timestep");
    if (!file || !*file)
    {
      Fail(path + " is corrupt: a DataSet without a file");
    }
    double time = 0.0;
    if (step)
    {
      char* end = nullptr;
      time = std::strtod(step, &end);
      if (!*step || *end || !std::isfinite(time))
      {
        Fail(path + " is corrupt: a DataSet's timestep is '" + step + "', not a number");
      }
      timed = true;
    }
    if (Extension(file) == ".pvd")
    {
      Fail(path + " names another collection (" + file + "): not read");
    }
    steps[time].push_back(Beside(path, file));
  }
  if (steps.empty())
  {
    Fail(path + " lists no data sets");
  }
  Input input;
  input.Path = path;
  input.Format = "ParaView data collection";
  for (const auto& step : steps)
  {
    input.Times.push_back(step.first);
  }
  const std::vector<double> times = input.Times;
  auto read = [path, steps, times](double time)
  {
    const std::vector<std::string>& files = steps.at(StepAt(times, time));
    vtkNew<vtkMultiBlockDataSet> parts;
    for (const std::string& file : files)
    {
      Progress("while reading " + file + " (named by " + path + ")");
      if (!Exists(file))
      {
        Fail("cannot read " + file + ", which " + path + " names (no such file)");
      }
      Input part = Open(file);
      if (!part.Data || vtkMolecule::SafeDownCast(part.Data))
      {
        Fail(path + " names " + file + ", which is not VTK data");
      }
      parts->SetBlock(parts->GetNumberOfBlocks(), part.Data);
    }
    return files.size() == 1 ? vtkSmartPointer<vtkDataObject>(parts->GetBlock(0))
                             : Flatten(parts);
  };
  input.Data = read(input.Times.front());
  if (timed)
  {
    input.ReadAt = read;
  }
  else
  {
    input.Times.clear();
  }
  return input;
}
}

Input Open(const std::string& path)
{
  struct stat status;
  if (stat(path.c_str(), &status) != 0)
  {
    Fail("cannot read " + path + " (no such file)");
  }
  if (S_ISDIR(status.st_mode))
  {
    Fail("cannot read " + path + ": it is a directory");
  }
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe)
    {
      Fail("cannot read " + path + " (not readable)");
    }
    if (probe.peek() == std::ifstream::traits_type::eof())
    {
      Fail(path + " is empty");
    }
  }
  const Format* format = Choose(path);
  if (!format)
  {
    const std::string extension = Extension(path);
    Fail((extension.empty() ? "no extension tells the format of " + path
                            : "unknown file type '" + extension + "' of " + path) +
      " (reads " + ReadableExtensions() + "; --formats lists them)");
  }
  if (!format->Available)
  {
    Fail(path + " (" + format->What + ") cannot be read by this build: its VTK lacks the module " +
      format->Module + " (" + format->Reader + ")");
  }
  // A scene's reader missing, its geometry's there: read that, and say what
  // is not shown.
  const std::string key = format->Key;
  const Format* scene = Find(key == "obj" ? "obj-scene" : key == "gltf" ? "gltf-scene" : "");
  if (scene && !scene->Available && (key == "gltf" || !MaterialLibrary(path).empty()))
  {
    std::fprintf(stderr,
      "vtkdeferred-render: %s: its materials are not shown: this build's VTK lacks the module %s "
      "(%s); its geometry is read by %s\n",
      path.c_str(), scene->Module, scene->Reader, format->Reader);
  }
  const bool collection = key == "pvd";
  if (collection && CollectionDepth > 0)
  {
    Fail(path + " is a collection inside a collection: not read");
  }
  CollectionDepth += collection ? 1 : 0;
  Input input = format->Open(path, format->What, static_cast<long long>(status.st_size));
  CollectionDepth -= collection ? 1 : 0;
  return input;
}

std::string FormatTable()
{
  std::ostringstream table;
  for (const Format& format : Formats())
  {
    char line[256];
    std::snprintf(line, sizeof(line), "  %-30s %-44s %s (%s)%s\n", format.Extensions, format.What,
      format.Reader, format.Module, format.Available ? "" : ": not in this build's VTK");
    table << line;
  }
  return table.str();
}

std::string ReadableExtensions()
{
  std::vector<std::string> all;
  for (const Format& format : Formats())
  {
    std::istringstream words(format.Extensions);
    std::string word;
    while (format.Available && words >> word)
    {
      const bool extension = word.size() > 1 && word[0] == '.' &&
        std::all_of(word.begin() + 1, word.end(), [](char c) { return std::isalnum(c); });
      if (extension && std::find(all.begin(), all.end(), word) == all.end())
      {
        all.push_back(word);
      }
    }
  }
  std::string text;
  for (const std::string& word : all)
  {
    text += (text.empty() ? "" : " ") + word;
  }
  return text;
}
}
