#include "trackline/output/mat.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <matio.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "trackline/output/csv.hpp"
#include "trackline/output/terminal_text.hpp"

namespace trackline::io {
namespace fs = std::filesystem;

std::optional<DataFormats> parse_data_formats(std::string_view word) {
  if (word == "csv") return DataFormats{true, false};
  if (word == "mat") return DataFormats{false, true};
  if (word == "both") return DataFormats{true, true};
  return std::nullopt;
}

MatValue MatValue::scalar(double value) { return column({value}); }

MatValue MatValue::column(std::vector<double> values) {
  MatValue v;
  v.kind = Kind::numbers;
  v.numbers = std::move(values);
  return v;
}

MatValue MatValue::string(std::string value) {
  MatValue v;
  v.kind = Kind::text;
  v.text = std::move(value);
  return v;
}

MatValue MatValue::strings(std::vector<std::string> values) {
  MatValue v;
  v.kind = Kind::texts;
  v.texts = std::move(values);
  return v;
}

MatValue MatValue::boolean(bool value) {
  MatValue v;
  v.kind = Kind::logical;
  v.numbers = {value ? 1.0 : 0.0};
  return v;
}

MatValue MatValue::record(std::vector<MatField> fields) {
  MatValue v;
  v.kind = Kind::record;
  v.fields = std::move(fields);
  return v;
}

std::string mat_name(std::string_view name) {
  constexpr std::size_t namelengthmax = 63;
  const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  std::string out;
  for (char c : name) out += letter(c) || (c >= '0' && c <= '9') || c == '_' ? c : '_';
  if (out.empty() || !letter(out.front())) out.insert(out.begin(), 'x');
  if (out.size() > namelengthmax) out.resize(namelengthmax);
  // A keyword cannot be a name after a dot (cases.case is a syntax error in MATLAB and Octave).
  static const std::set<std::string, std::less<>> keywords{
      "break",      "case",   "catch",         "classdef", "continue", "do",         "else",         "elseif",
      "end",        "endfor", "endfunction",   "endif",    "endwhile", "endswitch",  "for",          "function",
      "global",     "if",     "otherwise",     "parfor",   "persistent", "return",   "spmd",         "switch",
      "try",        "until",  "unwind_protect", "while",   "methods",  "properties", "events",       "enumeration"};
  if (keywords.count(out) != 0) out += '_';
  return out;
}

std::u16string mat_char_units(std::string_view text) {
  std::u16string out;
  out.reserve(text.size());
  while (!text.empty()) {
    const std::size_t length = utf8_sequence(text);
    const auto byte = [&](std::size_t i) { return static_cast<char32_t>(static_cast<unsigned char>(text[i])); };
    const auto tail = [&](std::size_t i) { return byte(i) & 0x3F; };
    char32_t c = U'\uFFFD';
    if (length == 1) c = byte(0);
    if (length == 2) c = (byte(0) & 0x1F) << 6 | tail(1);
    if (length == 3) c = (byte(0) & 0x0F) << 12 | tail(1) << 6 | tail(2);
    if (length == 4) c = (byte(0) & 0x07) << 18 | tail(1) << 12 | tail(2) << 6 | tail(3);
    if (c >= 0x10000) {
      out += static_cast<char16_t>(0xD800 + ((c - 0x10000) >> 10));
      out += static_cast<char16_t>(0xDC00 + ((c - 0x10000) & 0x3FF));
    } else {
      out += static_cast<char16_t>(c);
    }
    text.remove_prefix(length == 0 ? 1 : length);
  }
  return out;
}

std::string mat_header() {
  // At most 116 bytes (the MAT 5 header's text field).
  return "MATLAB 5.0 MAT-file, written by trackline (no creation date: the same values give the same bytes)";
}

MatValue mat_from_json(const Json& value) {
  if (value.is_object()) {
    std::vector<MatField> fields;
    for (const auto& [key, item] : value.items()) fields.push_back({key, mat_from_json(item)});
    return MatValue::record(std::move(fields));
  }
  if (value.is_null()) return MatValue::scalar(std::numeric_limits<double>::quiet_NaN());
  if (value.is_boolean()) return MatValue::boolean(value.get<bool>());
  if (value.is_number()) return MatValue::scalar(value.get<double>());
  if (value.is_string()) return MatValue::string(value.get<std::string>());
  // An array: numbers (and nulls) or strings, all of one kind.
  bool numbers = true, strings = true;
  for (const Json& item : value) {
    numbers = numbers && (item.is_number() || item.is_null());
    strings = strings && item.is_string();
  }
  if (numbers) {
    std::vector<double> column;
    for (const Json& item : value)
      column.push_back(item.is_null() ? std::numeric_limits<double>::quiet_NaN() : item.get<double>());
    return MatValue::column(std::move(column));
  }
  if (strings) return MatValue::strings(value.get<std::vector<std::string>>());
  throw std::invalid_argument("mat_from_json: an array that mixes kinds or holds objects: " + value.dump());
}

MatValue trajectory_mat(const std::vector<Sample>& samples, const YawInput& input) {
  const std::vector<std::string> names = trajectory_columns(input);
  std::vector<MatField> fields;
  fields.reserve(names.size());
  for (std::size_t c = 0; c < names.size(); ++c) {
    std::vector<double> column;
    column.reserve(samples.size());
    for (const Sample& s : samples) column.push_back(trajectory_value(s, c));
    fields.push_back({names[c], MatValue::column(std::move(column))});
  }
  return MatValue::record(std::move(fields));
}

namespace {

/// The matio functions trackline calls, from libmatio loaded at the first MAT file
/// (dlopen of its soname, TRACKLINE_MATIO_SONAME from CMakeLists.txt). Linked directly,
/// libmatio brings HDF5, curl, GnuTLS and Kerberos: about 35 more libraries, which took every
/// start of the CLI from 11 to 36 ms (farm-bench, `trackline --version`), --format mat or not.
struct Matio {
  decltype(&::Mat_VarFree) VarFree = nullptr;
  decltype(&::Mat_VarCreate) VarCreate = nullptr;
  decltype(&::Mat_VarCreateStruct) VarCreateStruct = nullptr;
  decltype(&::Mat_VarSetCell) VarSetCell = nullptr;
  decltype(&::Mat_VarSetStructFieldByIndex) VarSetStructFieldByIndex = nullptr;
  decltype(&::Mat_VarWrite) VarWrite = nullptr;
  decltype(&::Mat_CreateVer) CreateVer = nullptr;
  decltype(&::Mat_Close) Close = nullptr;
  decltype(&::Mat_LogInitFunc) LogInitFunc = nullptr;
};

/// The loaded functions, or why they could not be loaded (empty when they were).
struct LoadedMatio {
  Matio api;
  std::string problem;
};

LoadedMatio load_matio() {
  LoadedMatio loaded;
  // Never closed: the functions stay valid for the life of the process.
  void* library = ::dlopen(TRACKLINE_MATIO_SONAME, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* why = ::dlerror();
    loaded.problem = std::string("cannot load " TRACKLINE_MATIO_SONAME) + (why != nullptr ? ": " + std::string(why) : "") +
                     " (install Debian's libmatio11, or write --format csv)";
    return loaded;
  }
  const auto resolve = [&](auto& function, const char* name) {
    function = reinterpret_cast<std::remove_reference_t<decltype(function)>>(::dlsym(library, name));
    if (function == nullptr && loaded.problem.empty())
      loaded.problem = std::string(TRACKLINE_MATIO_SONAME " has no ") + name;
  };
  Matio& m = loaded.api;
  resolve(m.VarFree, "Mat_VarFree");
  resolve(m.VarCreate, "Mat_VarCreate");
  resolve(m.VarCreateStruct, "Mat_VarCreateStruct");
  resolve(m.VarSetCell, "Mat_VarSetCell");
  resolve(m.VarSetStructFieldByIndex, "Mat_VarSetStructFieldByIndex");
  resolve(m.VarWrite, "Mat_VarWrite");
  resolve(m.CreateVer, "Mat_CreateVer");
  resolve(m.Close, "Mat_Close");
  resolve(m.LogInitFunc, "Mat_LogInitFunc");
  return loaded;
}

/// Loaded once, on first use (thread-safe: a function-local static).
const LoadedMatio& loaded_matio() {
  static const LoadedMatio loaded = load_matio();
  return loaded;
}

/// Frees a matvar_t (and everything it owns) unless it has been handed over.
struct MatVarDeleter {
  void operator()(matvar_t* v) const noexcept { loaded_matio().api.VarFree(v); }
};
using MatVarPtr = std::unique_ptr<matvar_t, MatVarDeleter>;

/// matio reports its errors through a log function; the last message is kept for the
/// exception. matio's logger is global, so writers take turns.
std::mutex matio_mutex;
std::string matio_message;

void keep_matio_message(int /*log_level*/, char* message) { matio_message = message != nullptr ? message : ""; }

[[noreturn]] void fail(const fs::path& final_name, const std::string& what) {
  throw OutputError(OutputError::Kind::write,
                    "cannot write " + final_name.string() + ": " + what +
                        (matio_message.empty() ? std::string() : " (matio: " + matio_message + ")"));
}

/// `names` made unique in order: a repeated name gets "_2", "_3", ... (still <= 63 characters).
std::vector<std::string> unique_names(const std::vector<MatField>& fields) {
  std::set<std::string> taken;
  std::vector<std::string> out;
  for (const MatField& f : fields) {
    const std::string base = mat_name(f.name);
    std::string name = base;
    for (int k = 2; taken.count(name) != 0; ++k) {
      const std::string suffix = "_" + std::to_string(k);
      name = base.substr(0, std::min(base.size(), std::size_t{63} - suffix.size())) + suffix;
    }
    taken.insert(name);
    out.push_back(name);
  }
  return out;
}

/// The matio variable of `value`, named `name` (nullptr for a field or a cell).
MatVarPtr make_var(const char* name, const MatValue& value, const fs::path& final_name) {
  const Matio& matio = loaded_matio().api;
  matvar_t* made = nullptr;
  switch (value.kind) {
    case MatValue::Kind::numbers: {
      std::size_t dims[2] = {value.numbers.size(), 1};
      // matio copies the data; an empty column still needs a pointer.
      double none = 0.0;
      made = matio.VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                           value.numbers.empty() ? &none : const_cast<double*>(value.numbers.data()), 0);
      break;
    }
    case MatValue::Kind::logical: {
      std::size_t dims[2] = {1, 1};
      unsigned char bit = value.numbers.at(0) != 0.0 ? 1 : 0;
      made = matio.VarCreate(name, MAT_C_UINT8, MAT_T_UINT8, 2, dims, &bit, MAT_F_LOGICAL);
      break;
    }
    case MatValue::Kind::text: {
      // As MATLAB's char: UTF-16 code units, counted in the dimensions. Not MAT_T_UTF8, whose
      // count no byte length gives: Mat_VarCreate walks `dims` UTF-8 sequences from the
      // pointer (with the byte count it read past the string's end into the file), while
      // Octave reads `dims` bytes (with the sequence count it cut the text short).
      std::u16string units = mat_char_units(value.text);
      std::size_t dims[2] = {1, units.size()};
      char16_t none = 0;
      made = matio.VarCreate(name, MAT_C_CHAR, MAT_T_UTF16, 2, dims, units.empty() ? &none : units.data(), 0);
      break;
    }
    case MatValue::Kind::texts: {
      std::size_t dims[2] = {value.texts.size(), 1};
      MatVarPtr cell(matio.VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0));
      if (!cell) fail(final_name, "cannot create a cell array");
      for (std::size_t i = 0; i < value.texts.size(); ++i) {
        MatVarPtr item = make_var(nullptr, MatValue::string(value.texts[i]), final_name);
        // The cell owns the item from here (Mat_VarFree of the cell frees it).
        matio.VarSetCell(cell.get(), static_cast<int>(i), item.release());
      }
      return cell;
    }
    case MatValue::Kind::record: {
      const std::vector<std::string> names = unique_names(value.fields);
      std::vector<const char*> pointers;
      for (const std::string& n : names) pointers.push_back(n.c_str());
      std::size_t dims[2] = {1, 1};
      MatVarPtr record(matio.VarCreateStruct(name, 2, dims, pointers.empty() ? nullptr : pointers.data(),
                                           static_cast<unsigned>(pointers.size())));
      if (!record) fail(final_name, "cannot create a struct");
      for (std::size_t i = 0; i < names.size(); ++i) {
        MatVarPtr field = make_var(nullptr, value.fields[i].value, final_name);
        matio.VarSetStructFieldByIndex(record.get(), i, 0, field.release());
      }
      return record;
    }
  }
  if (made == nullptr) fail(final_name, std::string("cannot create variable ") + (name != nullptr ? name : "(field)"));
  return MatVarPtr(made);
}

/// Closes a mat_t on every way out.
struct MatFileCloser {
  void operator()(mat_t* m) const noexcept { loaded_matio().api.Close(m); }
};

}  // namespace

void write_mat_file(const fs::path& file, const fs::path& final_name, const std::vector<MatField>& variables) {
  const std::lock_guard<std::mutex> lock(matio_mutex);
  matio_message.clear();
  if (!loaded_matio().problem.empty()) fail(final_name, loaded_matio().problem);
  const Matio& matio = loaded_matio().api;
  matio.LogInitFunc("trackline", keep_matio_message);
  const std::string header = mat_header();
  std::unique_ptr<mat_t, MatFileCloser> mat(matio.CreateVer(file.c_str(), header.c_str(), MAT_FT_MAT5));
  if (!mat) fail(final_name, "cannot create " + file.filename().string());
  const std::vector<std::string> names = unique_names(variables);
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const MatVarPtr var = make_var(names[i].c_str(), variables[i].value, final_name);
    if (matio.VarWrite(mat.get(), var.get(), MAT_COMPRESSION_NONE) != 0)
      fail(final_name, "cannot write variable " + names[i] + " to " + file.filename().string());
  }
  // Mat_Close flushes the file: its result is the last write's.
  if (matio.Close(mat.release()) != 0) fail(final_name, "cannot close " + file.filename().string());
  // As for every file of a batch: the rename must publish data that is on disk.
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || (::fsync(fd) != 0 && errno != EINVAL)) {
    if (fd >= 0) ::close(fd);
    fail(final_name, "cannot flush " + file.filename().string());
  }
  ::close(fd);
}

void add_mat_file(OutputBatch& batch, const fs::path& file, const std::vector<MatField>& variables) {
  write_mat_file(batch.reserve(file), file, variables);
}

}  // namespace trackline::io
