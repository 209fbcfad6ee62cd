// Writes the files of one output folder all-or-nothing: each file goes to a hidden temporary
// name inside the folder and is renamed to its final name only by commit(). If the command fails
// before commit() (an exception unwinds the OutputDir), every temporary is removed, no final
// file is created or replaced, and a folder the OutputDir created is removed again, so a failed
// run never leaves half-written outputs.
//
//   propopt::OutputDir out(dir);          // creates dir if needed (InputError if it cannot)
//   out.write("trace.csv", csv_text);     // to dir/.trace.csv.<pid>.tmp
//   out.write("result.json", json_text);
//   out.commit();                         // renames all of them (POSIX rename: atomic per file)
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace propopt {

class OutputDir {
 public:
  explicit OutputDir(std::filesystem::path dir);
  ~OutputDir();  // removes the temporaries of an uncommitted folder
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  const std::filesystem::path& path() const { return dir_; }

  // Stages `name` (a plain file name, no folders) with `contents`. Writing the same name twice
  // replaces the staged contents. Throws std::runtime_error on an I/O failure.
  void write(const std::string& name, std::string_view contents);

  // The hidden temporary name write() stages `name` under (dir/.name.<pid>.tmp): where another
  // process (gnuplot drawing an image) writes a file that adopt() then stages.
  static std::filesystem::path temporary_path(const std::filesystem::path& dir, const std::string& name);

  // Stages the file another process wrote at temporary_path(path(), name), as write() would have.
  // Throws std::runtime_error if it is not there.
  void adopt(const std::string& name);

  // Renames every staged file to its final name. Nothing may be written afterwards.
  void commit();

  // Removes the staged files now (the destructor does the same).
  void discard() noexcept;

 private:
  struct Staged {
    std::string name;
    std::filesystem::path temporary;
  };
  Staged& stage(const std::string& name, const char* caller);  // checks the name; existing or new entry
  std::filesystem::path dir_;
  std::vector<Staged> staged_;
  bool committed_ = false;
  bool created_ = false;  // the folder did not exist before: removed again if left empty
};

}  // namespace propopt
