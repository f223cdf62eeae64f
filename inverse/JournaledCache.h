// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The finished evaluations of a journaled computation, by key: read back from its journal when a
// run resumes, and added to (and journaled) as evaluations finish, so that no evaluation is done
// twice, within a run or across an interruption. A record carries its key as some of its fields
// ("x" of a growth-fit evaluation; "cycle", "kb", "km" of a response cycle); the journal's first
// line holds everything else the evaluations depend on, so that key and journal together are the
// complete serialised inputs. Several caches may share a journal, each with its own key fields.
// Safe to use from several threads.

#include "inverse/EvaluationJournal.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace jointcal
{
  class JournaledCache
  {
  public:
    struct Entry
    {
      nlohmann::json record;
      bool resumed = false; // read back from the journal, not evaluated in this run
    };

    // journal may be null: the cache then holds this run's evaluations only.
    JournaledCache(EvaluationJournal *journal, std::vector<std::string> key_fields);

    // The entry with the key fields of `key` (a record, or its key fields alone), or null.
    const Entry *find(const nlohmann::json &key) const;
    // Keeps a finished record, appending it to the journal unless `journal` is false (when the
    // caller writes it, e.g. several in one write).
    const Entry &store(nlohmann::json record, bool journal = true);
    // The entry of `key`, from the cache or else from evaluate(), whose record is stored with the
    // key fields added. evaluate runs without the cache's lock (evaluations may run concurrently).
    const Entry &get(const nlohmann::json &key, const std::function<nlohmann::json()> &evaluate);

    std::size_t resumed() const { return resumed_; }           // records read back from the journal
    EvaluationJournal *journal() const { return journal_; }

  private:
    bool has_key(const nlohmann::json &record) const;       // false: another cache's record in a shared journal
    std::string key_of(const nlohmann::json &record) const; // the key fields, serialised

    EvaluationJournal *journal_;
    std::vector<std::string> key_fields_;
    std::map<std::string, Entry> entries_; // node-based: entries stay where they are
    std::size_t resumed_ = 0;
    mutable std::mutex mutex_;
  };
} // namespace jointcal
