// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/JournaledCache.h"

#include <stdexcept>

namespace jointcal
{
  JournaledCache::JournaledCache(EvaluationJournal *journal, std::vector<std::string> key_fields)
    : journal_(journal), key_fields_(std::move(key_fields))
  {
    if (!journal_)
      return;
    for (const auto &r : journal_->resumed())
      if (has_key(r) && entries_.emplace(key_of(r), Entry{r, true}).second)
        ++resumed_;
  }

  bool JournaledCache::has_key(const nlohmann::json &record) const
  {
    for (const auto &f : key_fields_)
      if (!record.contains(f))
        return false;
    return true;
  }

  std::string JournaledCache::key_of(const nlohmann::json &record) const
  {
    if (!has_key(record))
      throw std::logic_error("a journal record without its key fields");
    nlohmann::json key = nlohmann::json::object();
    for (const auto &f : key_fields_)
      key[f] = record.at(f);
    return key.dump(); // doubles are written to round-trip, so a key read back matches its original
  }

  const JournaledCache::Entry *JournaledCache::find(const nlohmann::json &key) const
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = entries_.find(key_of(key));
    return it == entries_.end() ? nullptr : &it->second;
  }

  const JournaledCache::Entry &JournaledCache::store(nlohmann::json record, const bool journal)
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (journal && journal_)
      journal_->append(record);
    const std::string key = key_of(record);
    return entries_.emplace(key, Entry{std::move(record), false}).first->second; // the first of two alike stays
  }

  const JournaledCache::Entry &JournaledCache::get(const nlohmann::json &key,
                                                   const std::function<nlohmann::json()> &evaluate)
  {
    if (const Entry *e = find(key))
      return *e;
    nlohmann::json record = evaluate();
    for (const auto &f : key_fields_)
      record[f] = key.at(f);
    return store(std::move(record));
  }
} // namespace jointcal
