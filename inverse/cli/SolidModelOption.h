// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The indentation commands' `--model`: the solid (poroelastic, viscoelastic, poroviscoelastic), or
// several, comma-separated, to compare. The fidelity words it once took (closed-form, fe) are
// pointed to `--fidelity`.

#include "forward/indentation/IndentationModel.h"
#include "forward/indentation/SolidRelaxation.h"
#include "forward/io/InputError.h"

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace jointcal
{
  inline std::vector<SolidModel> solid_models_of(const std::string &list)
  {
    std::vector<SolidModel> models;
    std::stringstream ss(list);
    for (std::string w; std::getline(ss, w, ',');)
      {
        SolidModel m;
        IndentationModelKind level;
        if (w.empty())
          continue;
        if (from_word(indentation_models(), w, level))
          throw InputError("option --model: '" + w + "' is a fidelity level: give --fidelity " + w +
                           " (--model names the solid: " + known_words(solid_models()) + ")");
        if (!from_word(solid_models(), w, m))
          throw InputError("option --model: unknown solid '" + w + "' (known: " + known_words(solid_models()) + ")");
        if (std::find(models.begin(), models.end(), m) == models.end())
          models.push_back(m);
      }
    if (models.empty())
      throw InputError("option --model: no solid model given (known: " + known_words(solid_models()) + ")");
    return models;
  }
} // namespace jointcal
