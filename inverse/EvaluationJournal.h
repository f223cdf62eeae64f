// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// An append-only journal of forward evaluations: one JSON object per line, flushed to disk after
// every record, so an interrupted run loses at most the evaluation in progress and a resumed run
// reads back every finished one. The first line names the inputs the journal belongs to; resuming
// against different inputs is refused with a message naming the journal.
// Under MPI, rank 0 alone reads and writes the file: every rank gets the records read back (and
// any error, on every rank), and append on the other ranks does nothing.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace jointcal
{
  class EvaluationJournal
  {
  public:
    // resume = false starts a new journal (replacing any old one); resume = true reads the finished
    // records of an existing one (a torn last line from an interruption is dropped) and appends.
    EvaluationJournal(const std::string &path, const nlohmann::json &inputs, bool resume);
    ~EvaluationJournal();
    EvaluationJournal(const EvaluationJournal &) = delete;
    EvaluationJournal &operator=(const EvaluationJournal &) = delete;

    const std::string &path() const { return path_; }
    const std::vector<nlohmann::json> &resumed() const { return resumed_; } // records read back
    void append(const nlohmann::json &record);                              // durable on return
    void append_all(const std::vector<nlohmann::json> &records);           // one write, durable on return

  private:
    void open_file(const nlohmann::json &inputs, bool resume); // rank 0
    void write_line(const std::string &line);
    std::string path_;
    std::vector<nlohmann::json> resumed_;
    int fd_ = -1;
  };
} // namespace jointcal
