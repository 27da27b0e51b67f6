// Arguments and ParseNumberList.
#include <manipopt/solver/cli/arguments.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <manipopt/core/error.h>
#include <manipopt/solver/spec/config_loader.h>

namespace manipopt::cli {

Arguments::Arguments(const std::vector<std::string>& args, const std::vector<std::string>& valued,
                     const std::vector<std::string>& switches) {
  auto contains = [](const std::vector<std::string>& list, const std::string& item) {
    return std::find(list.begin(), list.end(), item) != list.end();
  };
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.size() < 2 || arg.compare(0, 2, "--") != 0) {
      positional_.push_back(arg);
    } else if (contains(switches, arg)) {
      values_[arg] = "";
    } else if (contains(valued, arg)) {
      if (i + 1 >= args.size()) throw Error("needs a value", "", arg);
      if (values_.count(arg)) throw Error("given more than once", "", arg);
      values_[arg] = args[++i];
    } else {
      throw Error("unknown option (see --help)", "", arg);
    }
  }
}

std::string Arguments::Get(const std::string& flag, const std::string& fallback) const {
  const auto it = values_.find(flag);
  return it == values_.end() ? fallback : it->second;
}

Eigen::VectorXd ParseNumberList(const std::string& text, const std::string& file,
                                const std::string& key, int line) {
  // Values are separated by commas or whitespace; a comma with nothing before it, between it and
  // the next one or after it is a missing value, not something to step over.
  std::vector<double> values;
  bool after_comma = false, any = false;
  size_t i = 0;
  auto missing = [&]() {
    throw Error("a value is missing between commas (or before or after one)", file, key, line);
  };
  while (i < text.size()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (c == ',') {
      if (!any || after_comma) missing();
      after_comma = true;
      ++i;
      continue;
    }
    size_t end = i;
    while (end < text.size() && text[end] != ',' &&
           !std::isspace(static_cast<unsigned char>(text[end]))) {
      ++end;
    }
    const std::string token = text.substr(i, end - i);
    char* parsed_end = nullptr;
    const double value = std::strtod(token.c_str(), &parsed_end);
    if (parsed_end != token.c_str() + token.size() || token.empty()) {
      throw Error("'" + token + "' is not a number", file, key, line);
    }
    if (!std::isfinite(value)) {
      throw Error("'" + token + "' is not a finite number", file, key, line);
    }
    values.push_back(value);
    any = true;
    after_comma = false;
    i = end;
  }
  if (after_comma) missing();
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

std::vector<std::string> TakeRepeated(std::vector<std::string>* args, const std::string& flag) {
  std::vector<std::string> values, rest;
  for (size_t i = 0; i < args->size(); ++i) {
    if ((*args)[i] == flag) {
      if (i + 1 >= args->size()) throw Error("needs a value", "", flag);
      values.push_back((*args)[++i]);
    } else {
      rest.push_back((*args)[i]);
    }
  }
  *args = rest;
  return values;
}

Error InCommandLineTerms(const Error& error) {
  const auto flag = [](const std::string& name) {
    return name == kOverrideSource ? std::string("--set") : name;
  };
  return Error(error.message(), flag(error.file()), flag(error.key()), error.line());
}

std::vector<std::string> PackagePaths(std::vector<std::string>* args) {
  std::vector<std::string> folders = TakeRepeated(args, "--package-path");
  for (std::string& folder : folders) {
    std::error_code error;
    const std::filesystem::path absolute = std::filesystem::absolute(folder, error);
    if (!error) folder = absolute.string();
  }
  return folders;
}

}  // namespace manipopt::cli
