#include "core/io/mesh_io2_detail.h"
#include "core/io/text_scan.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <utility>

namespace vdt::mesh_io2_detail {
namespace {

// PLY, ASCII or binary: any elements and properties; "vertex" needs x, y
// (z optional), "face" a list "vertex_indices" (or "vertex_index").
class PlyReader {
public:
  PlyReader(const std::string& data, const std::string& file) : data_(data), file_(file) {}

  RawMesh read() {
    readHeader();
    RawMesh raw;
    for (const Element& element : elements_) {
      const bool isVertex = element.name == "vertex";
      const bool isFace = element.name == "face";
      if (element.properties.empty())
        continue; // nothing to read, and a huge count must not become a long empty loop
      for (long i = 0; i < element.count; ++i) {
        OpenMesh::Vec3d p(0.0, 0.0, 0.0);
        if (format_ == Encoding::Ascii)
          skipBlanks();
        const long firstLine = line_;
        for (const Property& prop : element.properties) {
          if (prop.countType != Type::None) {
            const long n = integer(value(prop.countType), "a list length");
            if (n < 0)
              text::fail(file_, line_, "negative list length");
            face_.clear();
            for (long j = 0; j < n; ++j) {
              const double v = value(prop.type);
              if (isFace && prop.name == faceList_)
                face_.push_back(integer(v, "a vertex index"));
            }
            if (isFace && prop.name == faceList_)
              addTriangle(raw, face_, file_, firstLine);
          } else {
            const double v = value(prop.type);
            if (isVertex) {
              if (prop.name == "x")
                p[0] = v;
              else if (prop.name == "y")
                p[1] = v;
              else if (prop.name == "z")
                p[2] = v;
            }
          }
        }
        if (isVertex) {
          raw.points.push_back(p);
          raw.pointLines.push_back(firstLine);
        }
      }
    }
    skipBlanks();
    if (pos_ < data_.size() && format_ == Encoding::Ascii)
      text::fail(file_, line_, "unexpected content after the last element");
    return raw;
  }

private:
  enum class Type { None, Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
  enum class Encoding { Ascii, LittleEndian, BigEndian };
  struct Property {
    std::string name;
    Type type = Type::None;
    Type countType = Type::None; // not None for a list
  };
  struct Element {
    std::string name;
    long count = 0;
    std::vector<Property> properties;
  };

  Type parseType(std::string_view name) {
    static const std::pair<std::string_view, Type> names[] = {
        {"char", Type::Int8},      {"int8", Type::Int8},       {"uchar", Type::UInt8},
        {"uint8", Type::UInt8},    {"short", Type::Int16},     {"int16", Type::Int16},
        {"ushort", Type::UInt16},  {"uint16", Type::UInt16},   {"int", Type::Int32},
        {"int32", Type::Int32},    {"uint", Type::UInt32},     {"uint32", Type::UInt32},
        {"float", Type::Float32},  {"float32", Type::Float32}, {"double", Type::Float64},
        {"float64", Type::Float64}};
    for (const auto& [n, t] : names)
      if (n == name)
        return t;
    text::fail(file_, line_, text::quote(name) + " is not a PLY property type");
  }

  static std::size_t sizeOf(Type t) {
    switch (t) {
    case Type::Int8:
    case Type::UInt8:
      return 1;
    case Type::Int16:
    case Type::UInt16:
      return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32:
      return 4;
    case Type::Float64:
      return 8;
    case Type::None:
      break;
    }
    return 0;
  }

  void readHeader() {
    std::string_view line;
    if (!nextHeaderLine(line) || line != "ply")
      text::fail(file_, 1, "not a PLY file (the first line must be 'ply')");
    bool haveFormat = false;
    while (true) {
      if (!nextHeaderLine(line))
        text::fail(file_, line_, "the header has no 'end_header'");
      std::vector<std::string_view> tokens = text::splitBlanks(line);
      if (tokens.empty() || tokens[0] == "comment" || tokens[0] == "obj_info")
        continue;
      if (tokens[0] == "end_header")
        break;
      if (tokens[0] == "format" && tokens.size() == 3) {
        if (tokens[1] == "ascii")
          format_ = Encoding::Ascii;
        else if (tokens[1] == "binary_little_endian")
          format_ = Encoding::LittleEndian;
        else if (tokens[1] == "binary_big_endian")
          format_ = Encoding::BigEndian;
        else
          text::fail(file_, line_, text::quote(tokens[1]) + " is not a PLY format");
        haveFormat = true;
      } else if (tokens[0] == "element" && tokens.size() == 3) {
        long count = text::parseInteger(tokens[2], file_, line_);
        if (count < 0)
          text::fail(file_, line_, "negative element count");
        elements_.push_back({std::string(tokens[1]), count, {}});
      } else if (tokens[0] == "property" && !elements_.empty()) {
        Property prop;
        if (tokens.size() == 5 && tokens[1] == "list") {
          prop.countType = parseType(tokens[2]);
          prop.type = parseType(tokens[3]);
          prop.name = tokens[4];
          if (prop.countType == Type::Float32 || prop.countType == Type::Float64)
            text::fail(file_, line_, "a list length must have an integer type");
        } else if (tokens.size() == 3) {
          prop.type = parseType(tokens[1]);
          prop.name = tokens[2];
        } else {
          text::fail(file_, line_,
                     "a property must be 'property TYPE NAME' or 'property list TYPE TYPE NAME'");
        }
        elements_.back().properties.push_back(prop);
      } else {
        text::fail(file_, line_, "unexpected header line " + text::quote(line));
      }
    }
    if (!haveFormat)
      text::fail(file_, line_, "the header has no 'format' line");
    const Element* vertex = find("vertex");
    const Element* face = find("face");
    if (!vertex || !has(*vertex, "x", false) || !has(*vertex, "y", false))
      text::fail(file_, 0, "no 'vertex' element with x and y properties");
    if (!face)
      text::fail(file_, 0, "no 'face' element");
    for (const char* name : {"vertex_indices", "vertex_index"})
      if (has(*face, name, true))
        faceList_ = name;
    if (faceList_.empty())
      text::fail(file_, 0, "the 'face' element has no 'vertex_indices' list");
    // From here line_ is the line being read; in binary data there are none.
    line_ = format_ == Encoding::Ascii ? line_ + 1 : 0;
    lastLine_ = line_ - 1;
  }

  const Element* find(std::string_view name) const {
    for (const Element& e : elements_)
      if (e.name == name)
        return &e;
    return nullptr;
  }

  static bool has(const Element& e, std::string_view name, bool list) {
    for (const Property& p : e.properties)
      if (p.name == name && (p.countType != Type::None) == list)
        return true;
    return false;
  }

  bool nextHeaderLine(std::string_view& line) {
    if (pos_ >= data_.size())
      return false;
    std::size_t end = data_.find('\n', pos_);
    if (end == std::string_view::npos)
      end = data_.size();
    line = std::string_view(data_).substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r')
      line.remove_suffix(1);
    pos_ = end + 1;
    ++line_;
    return true;
  }

  void skipBlanks() {
    while (pos_ < data_.size() && (text::isBlank(data_[pos_]) || data_[pos_] == '\n')) {
      if (data_[pos_] == '\n')
        ++line_;
      ++pos_;
    }
  }

  double value(Type type) {
    if (format_ == Encoding::Ascii) {
      skipBlanks();
      if (pos_ >= data_.size()) // name the last line with data, not the empty one after it
        text::fail(file_, lastLine_, "the file ends before all elements the header announces");
      lastLine_ = line_;
      std::size_t start = pos_;
      while (pos_ < data_.size() && !text::isBlank(data_[pos_]) && data_[pos_] != '\n')
        ++pos_;
      return text::parseDouble(std::string_view(data_).substr(start, pos_ - start), file_, line_);
    }
    const std::size_t size = sizeOf(type);
    if (pos_ > data_.size() || data_.size() - pos_ < size)
      text::fail(file_, 0, "the file ends before all elements the header announces");
    unsigned char bytes[8];
    std::memcpy(bytes, data_.data() + pos_, size);
    pos_ += size;
    if ((format_ == Encoding::BigEndian) != (std::endian::native == std::endian::big))
      std::reverse(bytes, bytes + size);
    switch (type) {
    case Type::Int8:
      return static_cast<double>(load<std::int8_t>(bytes));
    case Type::UInt8:
      return static_cast<double>(load<std::uint8_t>(bytes));
    case Type::Int16:
      return static_cast<double>(load<std::int16_t>(bytes));
    case Type::UInt16:
      return static_cast<double>(load<std::uint16_t>(bytes));
    case Type::Int32:
      return static_cast<double>(load<std::int32_t>(bytes));
    case Type::UInt32:
      return static_cast<double>(load<std::uint32_t>(bytes));
    case Type::Float32:
      return static_cast<double>(load<float>(bytes));
    case Type::Float64:
      return load<double>(bytes);
    case Type::None:
      break;
    }
    return 0;
  }

  template <class T> static T load(const unsigned char* bytes) {
    T v;
    std::memcpy(&v, bytes, sizeof v);
    return v;
  }

  long integer(double v, const char* what) {
    if (!(v == std::floor(v)) || std::fabs(v) > 1e15)
      text::fail(file_, line_, std::string(what) + " must be a whole number");
    return static_cast<long>(v);
  }

  const std::string& data_;
  const std::string& file_;
  std::size_t pos_ = 0;
  long line_ = 0;
  long lastLine_ = 0;
  Encoding format_ = Encoding::Ascii;
  std::vector<Element> elements_;
  std::string faceList_;
  std::vector<long> face_;
};

} // namespace

RawMesh parsePly(const std::string& data, const std::string& file) {
  return PlyReader(data, file).read();
}

} // namespace vdt::mesh_io2_detail
