#include "inverse/CsvCells.h"

#include "forward/ParameterFile.h"

#include <cmath>
#include <sstream>

namespace jointcal
{
  std::string csv_trim(const std::string &s)
  {
    const auto b = s.find_first_not_of(" \t\r\"");
    const auto e = s.find_last_not_of(" \t\r\"");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  }

  std::vector<std::string> split_csv_line(const std::string &line)
  {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ','))
      cells.push_back(csv_trim(cell));
    if (!line.empty() && line.back() == ',')
      cells.emplace_back();
    return cells;
  }

  std::string csv_where(const std::string &file, std::size_t line) { return file + ":" + std::to_string(line) + ": "; }

  double csv_number(const std::string &cell, const std::string &column, const std::string &at)
  {
    std::size_t used = 0;
    double v = 0;
    try
      {
        v = std::stod(cell, &used);
      }
    catch (const std::exception &)
      {
        used = 0;
      }
    if (cell.empty() || used != cell.size()) // stod accepts "nan" and "inf"; anything else unparsed is not a number
      throw InputError(at + "column '" + column + "': '" + cell + "' is not a number");
    if (!std::isfinite(v))
      throw InputError(at + "column '" + column + "': '" + cell + "' is not finite");
    return v;
  }
} // namespace jointcal
