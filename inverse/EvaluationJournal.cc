// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/EvaluationJournal.h"

#include "forward/ParameterFile.h"
#include "inverse/EvaluationPool.h" // on_root
#include "forward/io/InputIdentity.h"
#include "inverse/Version.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace jointcal
{
  namespace
  {
    // The complete lines of a journal (a line without its newline is a torn write and dropped).
    std::vector<std::string> complete_lines(const std::string &path)
    {
      std::ifstream in(path, std::ios::binary);
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      std::vector<std::string> lines;
      for (std::size_t begin = 0, end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1)
        lines.push_back(text.substr(begin, end - begin));
      return lines;
    }
  } // namespace

  EvaluationJournal::EvaluationJournal(const std::string &path, const nlohmann::json &inputs, const bool resume)
    : path_(path)
  {
    // Rank 0 opens the file; every rank receives what it read back.
    const std::string records = on_root([&]() {
      open_file(inputs, resume);
      return nlohmann::json(resumed_).dump();
    });
    if (fd_ < 0)
      for (const auto &r : nlohmann::json::parse(records))
        resumed_.push_back(r);
  }

  void EvaluationJournal::open_file(const nlohmann::json &given_inputs, const bool resume)
  {
    // The program's version belongs to the identity; the comparison is of what the file holds
    // (a NaN is written as null).
    nlohmann::json inputs = given_inputs.is_object() ? given_inputs : nlohmann::json{{"inputs", given_inputs}};
    inputs["program"] = version_string();
    inputs = nlohmann::json::parse(inputs.dump());
    const std::string &path = path_;
    std::vector<std::string> lines = resume ? complete_lines(path) : std::vector<std::string>{};
    if (!lines.empty())
      {
        nlohmann::json header;
        try
          {
            header = nlohmann::json::parse(lines[0]);
          }
        catch (const nlohmann::json::exception &)
          {
            throw InputError(path + ":1: not an evaluation journal");
          }
        if (!header.is_object()) // valid JSON, but not the header object (value() below would throw)
          throw InputError(path + ":1: not an evaluation journal");
        const std::string difference = first_difference(header.value("inputs", nlohmann::json()), inputs);
        if (!difference.empty()) // another version's results may differ: only a fresh start helps
          throw InputError(path + ":1: the journal belongs to other inputs (" + difference + "); " +
                           (difference.rfind("program ", 0) == 0 ? "start without it"
                                                                 : "give the options it was written with, or start without it"));
        for (std::size_t i = 1; i < lines.size(); ++i)
          try
            {
              resumed_.push_back(nlohmann::json::parse(lines[i]));
            }
          catch (const nlohmann::json::exception &)
            {
              throw InputError(path + ":" + std::to_string(i + 1) + ": malformed journal record");
            }
      }
    // Rewrite the finished part (dropping a torn line) in a temporary file, then rename it into place.
    const std::string temporary = path + ".tmp";
    fd_ = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd_ < 0)
      throw InputError(path + ": cannot write the journal: " + std::strerror(errno));
    if (lines.empty())
      lines.push_back(nlohmann::json{{"journal", "jointcal evaluations"}, {"inputs", inputs}}.dump());
    std::string text;
    for (const auto &l : lines)
      text += l + "\n";
    write_line(text);
    if (std::rename(temporary.c_str(), path.c_str()) != 0)
      throw InputError(path + ": cannot write the journal: " + std::strerror(errno));
  }

  EvaluationJournal::~EvaluationJournal()
  {
    if (fd_ >= 0)
      ::close(fd_);
  }

  void EvaluationJournal::append(const nlohmann::json &record)
  {
    if (fd_ >= 0)
      write_line(record.dump() + "\n");
  }

  void EvaluationJournal::append_all(const std::vector<nlohmann::json> &records)
  {
    std::string text;
    for (const auto &r : records)
      text += r.dump() + "\n";
    if (!text.empty() && fd_ >= 0)
      write_line(text);
  }

  void EvaluationJournal::write_line(const std::string &text)
  {
    for (std::size_t done = 0; done < text.size();)
      {
        const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR)
          continue;
        if (n < 0)
          throw InputError(path_ + ": cannot write the journal: " + std::strerror(errno));
        done += std::size_t(n);
      }
    ::fsync(fd_);
  }
} // namespace jointcal
