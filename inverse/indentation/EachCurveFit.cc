// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/indentation/EachCurveFit.h"

#include "forward/ParameterFile.h"
#include "forward/io/AtomicFile.h"
#include "forward/io/RunRecord.h"
#include "inverse/EvaluationJournal.h"
#include "inverse/EvaluationPool.h"
#include "inverse/FitStatistics.h"
#include "inverse/RunOutputs.h"
#include "inverse/indentation/CurveMetadataFile.h"
#include "inverse/indentation/IndentationReader.h"
#include "inverse/indentation/PermeabilityFitOutput.h"
#include "inverse/statistics/GroupTests.h"

#include <deal.II/base/timer.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <thread>

namespace jointcal
{
  namespace
  {
    using json = nlohmann::json;

    // One unit of work: a curve read, or a file that could not be read.
    struct Item
    {
      std::string file, hash; // the file and its FNV-1a 64-bit hash: a changed file is fitted again
      IndentationCurve curve;
      std::string read_error; // non-empty: the file's message
    };

    std::vector<Item> read_items(const CurveSources &s)
    {
      std::vector<Item> items;
      for (const std::string &file : s.files)
        {
          const std::string hash = file_hash(file);
          try
            {
              for (IndentationCurve &c : read_indentation_curves(file, s.defaults, s.columns))
                items.push_back({file, hash, std::move(c), ""});
            }
          catch (const InputError &e)
            {
              items.push_back({file, hash, {}, e.what()});
            }
        }
      if (!s.metadata.empty())
        {
          std::vector<IndentationCurve> curves;
          for (const Item &i : items)
            if (i.read_error.empty())
              curves.push_back(i.curve);
          read_curve_metadata(s.metadata, curves, curves.size() == items.size());
          std::size_t k = 0;
          for (Item &i : items)
            if (i.read_error.empty())
              i.curve = curves[k++];
        }
      return items;
    }

    json key_of(const Item &i)
    {
      return {{"file", i.file}, {"fnv1a64", i.hash}, {"curve", i.read_error.empty() ? i.curve.name : ""}};
    }
    json key_of(const json &row) { return {{"file", row["file"]}, {"fnv1a64", row["fnv1a64"]}, {"curve", row["curve"]}}; }

    std::string joined(const std::vector<std::string> &lines)
    {
      std::string text;
      for (const std::string &l : lines)
        text += (text.empty() ? "" : "\n") + l;
      return text;
    }

    // At most `points` samples of v, evenly spaced, for the figure.
    std::vector<double> thinned(const std::vector<double> &v, std::size_t points = 300)
    {
      if (v.size() <= points)
        return v;
      std::vector<double> out;
      for (std::size_t k = 0; k < points; ++k)
        out.push_back(v[k * (v.size() - 1) / (points - 1)]);
      return out;
    }

    // The row of one item: prepared and fitted with every model, or failed with its message.
    json fit_row(const Item &item, const EachCurveSettings &s)
    {
      dealii::Timer timer;
      json row = key_of(item);
      row["status"] = "failed", row["message"] = item.read_error, row["notes"] = "", row["warnings"] = "";
      row["model"] = "", row["rms_percent"] = nullptr, row["lag1_autocorrelation"] = nullptr;
      if (!item.read_error.empty())
        {
          row["seconds"] = timer.wall_time();
          return row;
        }
      try
        {
          IndentationCurve c = item.curve;
          prepare_curve(c, s.sources.corrections, s.sources.min_hold);
          row["notes"] = joined(c.prepared.notes);
          const ComparedFits fits = fit_and_compare({c}, s.start, s.models);
          const PermeabilityFitResult &r = fits.preferred();
          row["status"] = r.converged ? "fitted" : "not converged";
          row["message"] = r.converged ? "" : r.termination;
          row["model"] = solid_model_name(s.models[fits.chosen]);
          row["estimate_order"] = json::array(); // the fit's order (a JSON object's keys are sorted)
          for (const ParameterEstimate &e : r.estimates)
            row["estimate_order"].push_back(estimate_key(e.name));
          for (const ParameterEstimate &e : r.estimates)
            row["estimates"][estimate_key(e.name)] = {
              {"value", finite_or_null(e.value)}, {"lower95", finite_or_null(e.lower)},
              {"upper95", finite_or_null(e.upper)}, {"unit", e.unit}, {"interval", e.interval},
              {"determined", e.determined}};
          row["rms_percent"] = 100 * r.rms_residual;
          row["lag1_autocorrelation"] = finite_or_null(r.curves.front().lag1_autocorrelation);
          row["warnings"] = joined(r.warnings);
          if (s.models.size() > 1)
            for (const ModelEvidence &m : fits.evidence)
              row["comparison"][m.model] = {{"bic", m.bic}, {"aic", m.aic}, {"preferred", m.preferred}};
          const CurveFit &f = r.curves.front();
          row["figure"] = {{"time_s", thinned(f.time_s)}, {"data", thinned(f.data)}, {"model", thinned(f.model)}};
        }
      catch (const std::exception &e)
        {
          row["status"] = "failed", row["message"] = e.what();
        }
      catch (...) // nothing may leave a worker thread
        {
          row["status"] = "failed", row["message"] = "an unknown error";
        }
      row["seconds"] = timer.wall_time();
      return row;
    }

    // The rows of items[i] for i in `batch`, `threads` at a time.
    std::vector<json> fit_batch(const std::vector<Item> &items, const std::vector<std::size_t> &batch,
                                const EachCurveSettings &s)
    {
      std::vector<json> rows(batch.size());
      std::vector<std::thread> workers;
      for (unsigned int w = 0; w < std::min<std::size_t>(s.threads, batch.size()); ++w)
        workers.emplace_back([&, w] {
          for (std::size_t k = w; k < batch.size(); k += s.threads)
            rows[k] = fit_row(items[batch[k]], s);
        });
      for (std::thread &t : workers)
        t.join();
      return rows;
    }

    bool on_log_scale(const std::string &name) { return !(name == "nu" || name.rfind("w_", 0) == 0 || name.rfind("g_inf", 0) == 0); }

    // Row i of n, zero-padded to sort in order (at least 4 digits).
    std::string row_name(std::size_t i, std::size_t n)
    {
      const std::string digits = std::to_string(i);
      return std::string(std::max<std::size_t>(4, std::to_string(n).size()) - digits.size(), '0') + digits;
    }
  } // namespace

  std::vector<std::string> curve_files_in(const std::vector<std::string> &paths)
  {
    namespace fs = std::filesystem;
    std::vector<std::string> files;
    for (const std::string &p : paths)
      {
        if (!fs::is_directory(p))
          {
            files.push_back(p);
            continue;
          }
        std::vector<std::string> found;
        for (const auto &entry : fs::directory_iterator(p))
          if (entry.is_regular_file() && entry.path().filename().string().front() != '.')
            found.push_back(entry.path().string());
        if (found.empty())
          throw InputError(p + ": no files");
        std::sort(found.begin(), found.end());
        files.insert(files.end(), found.begin(), found.end());
      }
    return files;
  }

  json each_curve_statistics(const json &rows)
  {
    std::map<std::string, std::vector<double>> values;
    std::map<std::string, std::string> units;
    for (const auto &[name, row] : rows.items())
      if (row["status"] == "fitted")
        for (const auto &[key, e] : row["estimates"].items())
          if (e["determined"].get<bool>() && e["value"].is_number())
            values[key].push_back(e["value"].get<double>()), units[key] = e["unit"].get<std::string>();
    json stats = json::object();
    for (const auto &[key, v] : values)
      {
        const bool log = on_log_scale(key) && std::all_of(v.begin(), v.end(), [](double x) { return x > 0; });
        std::vector<double> x = v;
        if (log)
          for (double &y : x)
            y = std::log10(y);
        const Summary m = summarise(x);
        const double half = m.n > 1 ? student_t_975(m.n - 1) * m.se : NAN;
        auto back = [&](double y) { return log ? std::pow(10.0, y) : y; };
        stats[key] = {{"n", m.n},
                      {"scale", log ? "log10" : "linear"},
                      {"unit", units[key]},
                      {"mean", finite_or_null(back(m.mean))},
                      {"sd", finite_or_null(m.n > 1 ? m.sd : NAN)},
                      {"sd_unit", log ? "decades" : units[key]},
                      {"lower95_of_mean", finite_or_null(back(m.mean - half))},
                      {"upper95_of_mean", finite_or_null(back(m.mean + half))}};
      }
    return stats;
  }

  json fit_each_curve(const EachCurveSettings &s)
  {
    if (s.threads == 0)
      throw InputError("option --threads: at least 1");
    dealii::Timer timer;
    const std::vector<Item> items = read_items(s.sources);
    std::map<std::string, json> done; // by key
    std::unique_ptr<EvaluationJournal> journal;
    if (!s.journal.empty())
      {
        journal = std::make_unique<EvaluationJournal>(s.journal, s.identity, s.resume);
        for (const json &r : journal->resumed())
          if (r.contains("file") && r.contains("fnv1a64") && r.contains("curve"))
            done[key_of(r).dump()] = r;
      }
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < items.size(); ++i)
      if (!done.count(key_of(items[i]).dump()))
        todo.push_back(i);
    const std::size_t resumed = items.size() - todo.size();
    // Rounds of one batch of `threads` curves per rank; rank 0 journals each round's rows.
    const unsigned int ranks = mpi_ranks();
    const std::size_t per_round = std::size_t(ranks) * s.threads;
    for (std::size_t start = 0; start < todo.size(); start += per_round)
      {
        const std::size_t end = std::min(todo.size(), start + per_round);
        const std::size_t batches = (end - start + s.threads - 1) / s.threads;
        const std::vector<json> parts = spread_over_ranks(batches, [&](std::size_t b) {
          const std::vector<std::size_t> batch(todo.begin() + start + b * s.threads,
                                               todo.begin() + std::min(end, start + (b + 1) * s.threads));
          return json(fit_batch(items, batch, s));
        });
        std::vector<json> rows;
        for (const json &p : parts)
          for (const json &r : p)
            rows.push_back(r), done[key_of(r).dump()] = r;
        if (journal)
          journal->append_all(rows);
        if (s.progress && mpi_rank() == 0)
          std::fprintf(stderr, "fitted %zu of %zu curves (%.0f s)\n", end + resumed, items.size(), timer.wall_time());
      }

    json tree = {{"result_type", "fit-permeability --each"}, {"rows", json::object()}};
    unsigned int fitted = 0, failed = 0, unconverged = 0;
    for (std::size_t i = 0; i < items.size(); ++i)
      {
        const json &r = done.at(key_of(items[i]).dump());
        fitted += r["status"] == "fitted", failed += r["status"] == "failed", unconverged += r["status"] == "not converged";
        tree["rows"][row_name(i, items.size())] = r;
      }
    tree["group_statistics"] = each_curve_statistics(tree["rows"]);
    tree["counts"] = {{"curves", items.size()}, {"fitted", fitted}, {"not_converged", unconverged}, {"failed", failed},
                      {"resumed", resumed}};
    tree["seconds"] = timer.wall_time();
    return tree;
  }

  void write_each_curve_table(const std::string &file, const json &tree)
  {
    // The estimate columns: every estimate of any row, in order of first appearance.
    std::vector<std::string> names;
    std::map<std::string, std::string> units;
    for (const auto &[i, row] : tree["rows"].items())
      if (row.contains("estimate_order"))
        for (const json &key : row["estimate_order"])
          if (!units.count(key))
            names.push_back(key), units[key] = row["estimates"][key.get<std::string>()]["unit"].get<std::string>();
    auto quoted = [](const std::string &t) {
      std::string q = "\"";
      for (const char c : t)
        q += c == '"' ? std::string("\"\"") : std::string(1, c);
      return q + "\"";
    };
    auto number = [](const json &v) {
      if (!v.is_number())
        return std::string();
      char text[32];
      std::snprintf(text, sizeof text, "%.10g", v.get<double>());
      return std::string(text);
    };
    write_text_atomically(file, [&](std::ostream &out) {
      out << "file,curve,status,model";
      for (const std::string &n : names)
        for (const char *part : {"", " lower95", " upper95"})
          out << ',' << quoted(estimate_name(n) + part + " [" + units[n] + "]");
      out << ",rms_percent,lag1_autocorrelation,notes,warnings,message\n";
      for (const auto &[i, row] : tree["rows"].items())
        {
          out << quoted(row["file"]) << ',' << quoted(row["curve"]) << ',' << row["status"].get<std::string>() << ','
              << quoted(row["model"]);
          for (const std::string &n : names)
            {
              const bool has = row.contains("estimates") && row["estimates"].contains(n);
              for (const char *part : {"value", "lower95", "upper95"})
                out << ',' << (has ? number(row["estimates"][n][part]) : std::string());
            }
          out << ',' << number(row["rms_percent"]) << ',' << number(row["lag1_autocorrelation"]) << ','
              << quoted(row["notes"]) << ',' << quoted(row["warnings"]) << ',' << quoted(row["message"]) << '\n';
        }
    });
  }

  void print_each_curve_fits(const json &tree, std::FILE *out)
  {
    const json &n = tree["counts"];
    std::fprintf(out, "fitted %u curve(s) on their own: %u fitted, %u not converged, %u failed (%u resumed), %.1f s\n",
                 n["curves"].get<unsigned>(), n["fitted"].get<unsigned>(), n["not_converged"].get<unsigned>(),
                 n["failed"].get<unsigned>(), n["resumed"].get<unsigned>(), tree["seconds"].get<double>());
    auto value = [](const json &v) { return v.is_number() ? v.get<double>() : NAN; };
    for (const auto &[i, row] : tree["rows"].items())
      {
        std::fprintf(out, "  %s%s%s: %s", row["file"].get<std::string>().c_str(),
                     row["curve"] == row["file"] || row["curve"] == "" ? "" : " curve ",
                     row["curve"] == row["file"] ? "" : row["curve"].get<std::string>().c_str(),
                     row["status"].get<std::string>().c_str());
        if (row.contains("estimates") && row["estimates"].contains("K0"))
          {
            const json &k = row["estimates"]["K0"];
            std::fprintf(out, ", %s K0 = %.4g um^2 [%.4g, %.4g], RMS %.3g %%, lag-1 autocorrelation %.2f",
                         row["model"].get<std::string>().c_str(), value(k["value"]), value(k["lower95"]),
                         value(k["upper95"]), value(row["rms_percent"]), value(row["lag1_autocorrelation"]));
          }
        if (!row["message"].get<std::string>().empty())
          std::fprintf(out, ": %s", row["message"].get<std::string>().c_str());
        std::fprintf(out, "\n");
      }
    if (tree["group_statistics"].empty())
      return;
    std::fprintf(out, "group statistics over the %u fitted curve(s) (95 %% interval of the mean, Student t):\n",
                 n["fitted"].get<unsigned>());
    std::vector<std::string> order; // the fits' order of the estimates
    for (const auto &[i, row] : tree["rows"].items())
      if (row.contains("estimate_order"))
        for (const json &key : row["estimate_order"])
          if (tree["group_statistics"].contains(key) && std::find(order.begin(), order.end(), key) == order.end())
            order.push_back(key);
    for (const std::string &key : order)
      {
        const json &g = tree["group_statistics"][key];
        const std::string name = estimate_name(key);
        const bool log = g["scale"] == "log10";
        std::fprintf(out, "  %-28s %s mean %-10.4g %-12s SD %.3g %s, 95 %% interval [%.4g, %.4g], n = %u\n",
                     name.c_str(), log ? "geometric" : "         ", value(g["mean"]), g["unit"].get<std::string>().c_str(),
                     value(g["sd"]), g["sd_unit"].get<std::string>().c_str(), value(g["lower95_of_mean"]),
                     value(g["upper95_of_mean"]), g["n"].get<unsigned>());
      }
  }
} // namespace jointcal
