#pragma once
/// \file fuzzy.hpp
/// Everything of the library in one include.
#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/expression.hpp"
#include "fuzzy/hedge.hpp"
#include "fuzzy/io/description.hpp"
#include "fuzzy/io/fcl.hpp"
#include "fuzzy/io/fis.hpp"
#include "fuzzy/io/fll.hpp"
#include "fuzzy/membership.hpp"
#include "fuzzy/norms.hpp"
#include "fuzzy/rule.hpp"
#include "fuzzy/rule_parser.hpp"
#include "fuzzy/surface_table.hpp"
#include "fuzzy/variable.hpp"
