#pragma once
// Where the shipped data (models/, experiments/) is found at run time: no path of the
// source tree is compiled into the libraries, so an installed tree works after the
// sources are gone.
//
// Order: the environment variable MRMS_DATA_DIR (a folder holding models/ and
// experiments/), else share/mrm_suite next to the running program's bin/ folder: the
// installed tree (PREFIX/bin/collide -> PREFIX/share/mrm_suite) and the build tree
// (build/bin, build/tests -> build/share/mrm_suite, which links to the source folders).

#include <filesystem>
#include <string>

namespace mrms {

// The data root. Throws InputError naming MRMS_DATA_DIR and the folder looked in when
// neither is set or found (a program of another project that links the libraries: set
// MRMS_DATA_DIR, or pass explicit file paths).
std::filesystem::path data_dir();

// data_dir() / relative, e.g. data_file("experiments/table1.yaml"), with symbolic links
// resolved (the build tree's share folder names the source files).
std::filesystem::path data_file(const std::string& relative);

// share/mrm_suite relative to the folder of the running executable (/proc/self/exe):
// ../share/mrm_suite. Empty when the executable cannot be found.
std::filesystem::path installed_data_dir();

// data_file("experiments/table1.yaml"): the experiment every tool uses when none is given.
std::string default_experiment_path();

}  // namespace mrms
