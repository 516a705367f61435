// BBOB against COCO's own values (coco-bbob-d5-d20.tsv: every point and every optimum of f1 to
// f24, instances 1 to 5, dimensions 5 and 20; a table of COCO's values at the origin in 2, 3, 10
// and 40 dimensions, instances 101 and 9999) and IOHexperimenter's test points at the origin;
// the optimum's value at the optimum for dimensions 2 to 40 and several instances; the batch
// path against single evaluations, bit for bit; the ids.
#include <gfo/problems/bbob.hpp>
#include <gfo/problems/registry.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#ifndef GFO_BBOB_DATA_DIR
#error "GFO_BBOB_DATA_DIR must name the folder of the BBOB reference data"
#endif

namespace gfo {
namespace {

struct Row {
  int function = 0, instance = 0;
  std::size_t dimension = 0;
  bool optimum = false;
  std::vector<double> x;
  double f = 0.0;
};

std::vector<double> parse_list(const std::string& text) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
    values.push_back(std::stod(item));
  return values;
}

std::string data_path(const std::string& name) {
  return std::string(GFO_BBOB_DATA_DIR) + "/" + name;
}

// The rows of COCO's table; fails the calling test when the file is missing.
std::vector<Row> coco_rows() {
  std::vector<Row> rows;
  std::ifstream file(data_path("coco-bbob-d5-d20.tsv"));
  if (!file) {
    ADD_FAILURE() << "BBOB reference data not found: " << data_path("coco-bbob-d5-d20.tsv")
                  << " (COCO's values, committed in tests/data/bbob/)";
    return rows;
  }
  std::string line;
  std::getline(file, line);  // header
  while (std::getline(file, line)) {
    if (line.empty()) continue;
    std::stringstream stream(line);
    std::string fid, iid, dim, kind, x, f;
    std::getline(stream, fid, '\t');
    std::getline(stream, iid, '\t');
    std::getline(stream, dim, '\t');
    std::getline(stream, kind, '\t');
    std::getline(stream, x, '\t');
    std::getline(stream, f, '\t');
    Row row;
    row.function = std::stoi(fid);
    row.instance = std::stoi(iid);
    row.dimension = std::stoul(dim);
    row.optimum = kind == "opt";
    row.x = parse_list(x);
    row.f = std::stod(f);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string id_of(int function, std::size_t dimension, int instance) {
  return "bbob-f" + std::to_string(function) + "-" + std::to_string(dimension) +
         ":instance=" + std::to_string(instance);
}

TEST(Bbob, EveryPointOfCocoAgreesTo1e10) {
  const std::vector<Row> rows = coco_rows();
  ASSERT_EQ(rows.size(), 1680u);
  std::size_t points = 0;
  for (const Row& row : rows) {
    if (row.optimum) continue;
    const Problem problem = make_problem(id_of(row.function, row.dimension, row.instance));
    ASSERT_EQ(problem.dimension(), row.x.size());
    const double f = problem.objective(row.x);
    const double tolerance = 1e-10 * std::max(1.0, std::fabs(row.f));
    EXPECT_NEAR(f, row.f, tolerance) << problem.id << " at point " << points % 6;
    ++points;
  }
  EXPECT_EQ(points, 1440u);
}

TEST(Bbob, OptimaAreCocos) {
  for (const Row& row : coco_rows()) {
    if (!row.optimum) continue;
    const Problem problem = make_problem(id_of(row.function, row.dimension, row.instance));
    SCOPED_TRACE(problem.id);
    ASSERT_TRUE(problem.best_known.has_value());
    if (row.function == 20)  // COCO's f_opt is f at its x_opt here: computed, with a sine
      EXPECT_NEAR(problem.best_known->value, row.f, 1e-13 * std::fabs(row.f));
    else  // the same operations: the same bits
      EXPECT_EQ(problem.best_known->value, row.f);
    ASSERT_EQ(problem.best_known->x.size(), row.x.size());
    // f20's x_opt: COCO and IOHexperimenter round the constant differently (README of the data).
    const double tolerance = row.function == 20 ? 1e-9 : 1e-13;
    for (std::size_t i = 0; i < row.x.size(); ++i)
      EXPECT_NEAR(problem.best_known->x[i], row.x[i], tolerance) << "coordinate " << i;
  }
}

// IOHexperimenter's test points (another implementation, 10 digits); at the origin, where x is
// exact, its values hold to 5e-10 relative.
TEST(Bbob, OriginsOfIohExperimentersTestPoints) {
  for (const std::size_t dimension : {5u, 20u}) {
    const std::string path = data_path("bbobfitness" + std::to_string(dimension) + ".in");
    std::ifstream file(path);
    ASSERT_TRUE(file) << "BBOB reference data not found: " << path;
    std::string line;
    int origins = 0;
    while (std::getline(file, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      std::stringstream stream(line);
      int function = 0, instance = 0;
      std::string x;
      double f = 0.0;
      if (!(stream >> function >> instance >> x >> f)) continue;
      const std::vector<double> point = parse_list(x);
      if (std::any_of(point.begin(), point.end(), [](double v) { return v != 0.0; })) continue;
      const Problem problem = make_problem(id_of(function, dimension, instance));
      EXPECT_NEAR(problem.objective(point), f, 5e-10 * std::max(1.0, std::fabs(f))) << problem.id;
      ++origins;
    }
    EXPECT_EQ(origins, 120) << path;
  }
}

// f at the origin in other dimensions and instances than the table's, from COCO's own C code
// (coco-experiment 2.8.2, commit e6356d2e, its coco_get_bbob_problem, printed with %.17g).
struct CocoOrigin {
  int function;
  std::size_t dimension;
  int instance;
  double f;
};

TEST(Bbob, CocoAtTheOriginInDimensions2To40AndLaterInstances) {
  const std::vector<CocoOrigin> table = {
      {1, 2, 101, -19.252467199999998},
      {1, 2, 9999, 160.97732736},
      {1, 3, 101, -19.098803199999999},
      {1, 3, 9999, 163.3885152},
      {1, 10, 101, 32.900753279999996},
      {1, 10, 9999, 202.29361087999999},
      {1, 40, 101, 208.63451071999995},
      {1, 40, 9999, 392.20642368000006},
      {2, 2, 101, 7108890.0613594716},
      {2, 2, 9999, 460676.23874180519},
      {2, 3, 101, 7321323.6961245546},
      {2, 3, 9999, 2075830.2364545881},
      {2, 10, 101, 3512806.0826229835},
      {2, 10, 9999, 2548353.9307185165},
      {2, 40, 101, 23937037.588746976},
      {2, 40, 9999, 19108359.270791158},
      {3, 2, 101, 284.67144910051462},
      {3, 2, 9999, -790.95109194490419},
      {3, 3, 101, 305.17781332015477},
      {3, 3, 9999, -868.48730135430071},
      {3, 10, 101, 459.44774939163369},
      {3, 10, 9999, -372.33364683377351},
      {3, 40, 101, 1506.4074926704654},
      {3, 40, 9999, 387.98483893105367},
      {4, 2, 101, 232.42254987215421},
      {4, 2, 9999, -888.03084638753376},
      {4, 3, 101, 287.37304958554358},
      {4, 3, 9999, -891.65680063418017},
      {4, 10, 101, 436.77868931905579},
      {4, 10, 9999, -566.34243116810467},
      {4, 40, 101, 1320.2455169488505},
      {4, 40, 9999, 175.68806251869091},
      {5, 2, 101, -945},
      {5, 2, 9999, 95.890000000000001},
      {5, 3, 101, -929.18861169915806},
      {5, 3, 9999, 111.7013883008419},
      {5, 10, 101, -795.65236939063982},
      {5, 10, 9999, 245.23763060936017},
      {5, 40, 101, -210.09179470867105},
      {5, 40, 9999, 830.79820529132894},
      {6, 2, 101, 112043.89235443861},
      {6, 2, 9999, -239.37994150676775},
      {6, 3, 101, 108014.59407856432},
      {6, 3, 9999, 234978.03315595086},
      {6, 10, 101, 463804.66682824853},
      {6, 10, 9999, 311822.08120162855},
      {6, 40, 101, 938690.84736684849},
      {6, 40, 9999, 1608770.6315494322},
      {7, 2, 101, -208.98004655842067},
      {7, 2, 9999, -379.69628698407854},
      {7, 3, 101, 153.54790466306125},
      {7, 3, 9999, -628.25493980446788},
      {7, 10, 101, 305.94797775274901},
      {7, 10, 9999, -540.07231937523727},
      {7, 40, 101, 652.32166449300041},
      {7, 40, 9999, 1255.1078238791542},
      {8, 2, 101, 82.097066282140247},
      {8, 2, 9999, 1043.1515782431102},
      {8, 3, 101, 240.12015533974034},
      {8, 3, 9999, 1271.8383758994328},
      {8, 10, 101, 41536.009315640142},
      {8, 10, 9999, 26727.763389931391},
      {8, 40, 101, 158744.44150597823},
      {8, 40, 9999, 181305.83859821418},
      {9, 2, 101, -123.94},
      {9, 2, 9999, -75.689999999999998},
      {9, 3, 101, -117.44},
      {9, 3, 9999, -69.189999999999998},
      {9, 10, 101, -71.939999999999998},
      {9, 10, 9999, -23.689999999999998},
      {9, 40, 101, 123.06},
      {9, 40, 9999, 171.31},
      {10, 2, 101, 10306394.789255768},
      {10, 2, 9999, 45185.355536929063},
      {10, 3, 101, 18056336.95889917},
      {10, 3, 9999, 1560857.1748453025},
      {10, 10, 101, 4970104.4410569137},
      {10, 10, 9999, 2420488.8261659825},
      {10, 40, 101, 14864627.428722316},
      {10, 40, 9999, 15389182.926522192},
      {11, 2, 101, 12481657.474248111},
      {11, 2, 9999, 5270133.7977683265},
      {11, 3, 101, 686404.3500814836},
      {11, 3, 9999, 1063004.7503608374},
      {11, 10, 101, 450631.48311677616},
      {11, 10, 9999, 10499217.330885647},
      {11, 40, 101, 243204.36694616429},
      {11, 40, 9999, 16418780.742464764},
      {12, 2, 101, 10110488.388115063},
      {12, 2, 9999, 123360098.63491803},
      {12, 3, 101, 23523611.597653572},
      {12, 3, 9999, 28926771.302417796},
      {12, 10, 101, 54316736.393890873},
      {12, 10, 9999, 42419938.784597628},
      {12, 40, 101, 437749859.09941602},
      {12, 40, 9999, 503374296.98545539},
      {13, 2, 101, 1331.7065528309506},
      {13, 2, 9999, -10.868652596744937},
      {13, 3, 101, 1691.5264549564213},
      {13, 3, 9999, -156.99401239270981},
      {13, 10, 101, 1970.032287273167},
      {13, 10, 9999, 166.44995543924711},
      {13, 40, 101, 2847.5521567440874},
      {13, 40, 9999, 1757.9611958411874},
      {14, 2, 101, 7.2322704975753567},
      {14, 2, 9999, 31.854201269671542},
      {14, 3, 101, -83.96987464139535},
      {14, 3, 9999, 29.392084214953382},
      {14, 10, 101, -34.55568529516453},
      {14, 10, 9999, 40.453653332300107},
      {14, 40, 101, 15.601558949417765},
      {14, 40, 9999, 85.593699912512122},
      {15, 2, 101, 1027.7616482183651},
      {15, 2, 9999, 222.36522574048246},
      {15, 3, 101, 1071.8692598191881},
      {15, 3, 9999, 242.65177731621358},
      {15, 10, 101, 1415.9029308560675},
      {15, 10, 9999, 505.49141505764112},
      {15, 40, 101, 2620.1028471501877},
      {15, 40, 9999, 1784.8783878564223},
      {16, 2, 101, -62.949982761628078},
      {16, 2, 9999, -39.464208210467241},
      {16, 3, 101, 207.47715792661262},
      {16, 3, 9999, -47.515506061891813},
      {16, 10, 101, 49.139351704437914},
      {16, 10, 9999, 52.973365858052262},
      {16, 40, 101, -9.1804459509048257},
      {16, 40, 9999, 35.369490238642356},
      {17, 2, 101, 77.947024593718709},
      {17, 2, 9999, 320.45265836503359},
      {17, 3, 101, 59.719182591681175},
      {17, 3, 9999, 319.22490972097802},
      {17, 10, 101, 49.98492364301174},
      {17, 10, 9999, 324.12524504260938},
      {17, 40, 101, 58.539178460649737},
      {17, 40, 9999, 330.57746265412737},
      {18, 2, 101, 163.63934460261825},
      {18, 2, 9999, 423.002969816769},
      {18, 3, 101, 186.01082616469708},
      {18, 3, 9999, 388.77092442206072},
      {18, 10, 101, 88.014055114574262},
      {18, 10, 9999, 379.96110506269247},
      {18, 40, 101, 112.32336609831916},
      {18, 40, 9999, 393.33063759870981},
      {19, 2, 101, 181.66037374271977},
      {19, 2, 9999, 124.57037374271975},
      {19, 3, 101, 181.66037374271977},
      {19, 3, 9999, 124.57037374271975},
      {19, 10, 101, 181.66037374271977},
      {19, 10, 9999, 124.57037374271975},
      {19, 40, 101, 181.66037374271977},
      {19, 40, 9999, 124.57037374271977},
      {20, 2, 101, 6083.2954014933512},
      {20, 2, 9999, 5620.2154014933512},
      {20, 3, 101, 6085.7117816114669},
      {20, 3, 9999, 5622.631781611467},
      {20, 10, 101, 10899.256136018379},
      {20, 10, 9999, 10436.176136018379},
      {20, 40, 101, 35058.482109753488},
      {20, 40, 9999, 34595.402109753486},
      {21, 2, 101, 166.62272413286189},
      {21, 2, 9999, 183.52928076777937},
      {21, 3, 101, 180.65922958114299},
      {21, 3, 9999, 165.19990650288062},
      {21, 10, 101, 222.92902797874649},
      {21, 10, 9999, 221.68590046107272},
      {21, 40, 101, 239.53712038511586},
      {21, 40, 9999, 232.49045143479862},
      {22, 2, 101, 74.381109074089267},
      {22, 2, 9999, -100.15346516067694},
      {22, 3, 101, 58.917872805024558},
      {22, 3, 9999, -57.189446742026391},
      {22, 10, 101, 85.330796369641803},
      {22, 10, 9999, -39.246935088066323},
      {22, 40, 101, 92.622891788312998},
      {22, 40, 9999, -26.364006291043012},
      {23, 2, 101, -64.039366968197371},
      {23, 2, 9999, 15.278824212586045},
      {23, 3, 101, -126.81660886400614},
      {23, 3, 9999, 10.873606249262764},
      {23, 10, 101, -123.63699341629483},
      {23, 10, 9999, -6.7560939385420866},
      {23, 40, 101, -122.15405036253885},
      {23, 40, 9999, -7.8086158049481753},
      {24, 2, 101, 1018.346972897655},
      {24, 2, 9999, -100.05289164717013},
      {24, 3, 101, 1055.2334341497431},
      {24, 3, 9999, -60.14066848926241},
      {24, 10, 101, 1185.0036121507405},
      {24, 10, 9999, 28.569866682731501},
      {24, 40, 101, 1655.2060803264822},
      {24, 40, 9999, 557.89182198051549},
  };
  ASSERT_EQ(table.size(), 24u * 4u * 2u);
  for (const CocoOrigin& entry : table) {
    const Problem problem = make_problem(id_of(entry.function, entry.dimension, entry.instance));
    const std::vector<double> origin(entry.dimension, 0.0);
    EXPECT_NEAR(problem.objective(origin), entry.f, 1e-10 * std::max(1.0, std::fabs(entry.f)))
        << problem.id;
  }
}

TEST(Bbob, OptimumValueAtTheOptimumInDimensions2To40) {
  for (int function = 1; function <= kBbobFunctions; ++function) {
    for (std::size_t dimension = 2; dimension <= 40; ++dimension) {
      for (const int instance : {1, 2, 6, 15, 101, 9999}) {
        const Problem problem = make_problem(id_of(function, dimension, instance));
        const BestKnown& best = *problem.best_known;
        ASSERT_EQ(best.x.size(), dimension);
        for (double xi : best.x)
          ASSERT_TRUE(xi >= -5.0 && xi <= 5.0) << problem.id;
        const double tolerance =
            (function == 20 ? 1e-8 : 1e-12) * std::max(1.0, std::fabs(best.value));
        EXPECT_NEAR(problem.objective(best.x), best.value, tolerance) << problem.id;
      }
    }
  }
}

TEST(Bbob, OptimumIsBelowRandomPoints) {
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> uniform(-5.0, 5.0);
  for (int function = 1; function <= kBbobFunctions; ++function) {
    for (const std::size_t dimension : {2u, 7u, 40u}) {
      const Problem problem = make_problem(id_of(function, dimension, 3));
      std::vector<double> x(dimension);
      for (int k = 0; k < 50; ++k) {
        for (double& xi : x)
          xi = uniform(engine);
        EXPECT_GE(problem.objective(x), problem.best_known->value - 1e-9) << problem.id;
      }
    }
  }
}

TEST(Bbob, BatchEqualsSingleBitForBit) {
  std::mt19937_64 engine(11);
  std::uniform_real_distribution<double> uniform(-5.0, 5.0);
  for (int function = 1; function <= kBbobFunctions; ++function) {
    for (const std::size_t dimension : {2u, 3u, 10u, 17u, 40u}) {
      const Problem problem = make_problem(id_of(function, dimension, 2));
      ASSERT_TRUE(problem.objective_batch) << problem.id;
      const std::size_t count = 13;  // blocks of four and a tail
      std::vector<double> xs(count * dimension);
      for (double& v : xs)
        v = uniform(engine);
      std::copy(problem.best_known->x.begin(), problem.best_known->x.end(), xs.begin());
      std::vector<double> batch(count);
      problem.objective_batch(xs, batch);
      for (std::size_t k = 0; k < count; ++k) {
        const double single =
            problem.objective(std::span<const double>(xs.data() + k * dimension, dimension));
        EXPECT_EQ(std::memcmp(&single, &batch[k], sizeof single), 0)
            << problem.id << " point " << k << ": " << single << " vs " << batch[k];
      }
    }
  }
}

TEST(Bbob, IdsParse) {
  const Problem problem = make_problem("bbob-f15-10:instance=3");
  EXPECT_EQ(problem.id, "bbob-f15-10:instance=3");
  EXPECT_EQ(problem.dimension(), 10u);
  EXPECT_EQ(problem.lower, std::vector<double>(10, -5.0));
  EXPECT_EQ(problem.upper, std::vector<double>(10, 5.0));
  // f_opt does not depend on the dimension: COCO's f15, instance 3, as in its 5-D table.
  double coco_f_opt = 0.0;
  for (const Row& row : coco_rows())
    if (row.optimum && row.function == 15 && row.instance == 3 && row.dimension == 5)
      coco_f_opt = row.f;
  EXPECT_EQ(problem.best_known->value, coco_f_opt);
  EXPECT_NE(problem.description.find("Rastrigin, rotated"), std::string::npos);
  EXPECT_NE(problem.description.find("multi-modal with adequate global structure"),
            std::string::npos);
  EXPECT_NE(problem.source.find("RR-6829"), std::string::npos);
  EXPECT_EQ(make_problem("bbob-f15-10").id, "bbob-f15-10");
  EXPECT_EQ(make_problem("bbob-f15-10").best_known->value,
            make_problem("bbob-f15-10:instance=1").best_known->value);
  const auto docs = problem_parameter_docs("bbob-f1-2");
  ASSERT_EQ(docs.size(), 1u);
  EXPECT_EQ(docs[0].name, "instance");
  EXPECT_EQ(docs[0].default_value, "1");
}

// The message of the std::invalid_argument `read` (make_problem, outline_problem) throws for
// `id`; "" when it throws none.
template <typename Read>
std::string message_of(const Read& read, const std::string& id) {
  try {
    read(id);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

std::string error_of(const std::string& id) {
  return message_of(make_problem, id);
}

TEST(Bbob, BadIdsAreRefused) {
  for (const auto& [id, expected] :
       std::vector<std::pair<std::string, std::string>>{{"bbob-f0-10", "unknown problem"},
                                                        {"bbob-f25-10", "unknown problem"},
                                                        {"bbob-f3-1", ">= 2"},
                                                        {"bbob-f3-0", ">= 2"},
                                                        {"bbob-f3", "give its dimension"},
                                                        {"bbob-f15-1001", "at most 1000"},
                                                        {"bbob-f15-100000", "at most 1000"},
                                                        {"bbob-f3-10:instance=0", "instance"},
                                                        {"bbob-f3-10:instance=-2", "instance"},
                                                        {"bbob-f3-10:instance=100001", "instance"},
                                                        {"bbob-f3-10:instance=two", "instance"},
                                                        {"bbob-f3-10:seed=2", "seed"}}) {
    const std::string message = error_of(id);
    EXPECT_NE(message.find(expected), std::string::npos) << id << ": '" << message << "'";
  }
  EXPECT_THROW(bbob_function_info(0), std::invalid_argument);
  EXPECT_THROW(bbob_function_info(25), std::invalid_argument);
  ParameterReader none({}, "test");
  EXPECT_THROW(make_bbob(3, 1, none), std::invalid_argument);
  EXPECT_THROW(make_bbob(15, kBbobMaxDimension + 1, none), std::invalid_argument);
}

// A campaign file is read through outlines: they must tell what the built problems say.
TEST(Bbob, OutlinesAgreeWithTheBuiltProblems) {
  for (int function = 1; function <= kBbobFunctions; ++function)
    for (const std::string suffix : {"-2", "-7:instance=5", "-40:instance=12"}) {
      const std::string id = "bbob-f" + std::to_string(function) + suffix;
      const Problem problem = make_problem(id);
      const ProblemOutline outline = outline_problem(id);
      EXPECT_EQ(outline.id, problem.id);
      EXPECT_EQ(outline.dimension, problem.dimension());
      ASSERT_TRUE(outline.best_known_value) << id;
      EXPECT_EQ(*outline.best_known_value, problem.best_known->value) << id;
    }
  for (const std::string bad :
       {"bbob-f3-1001", "bbob-f3-1", "bbob-f3-10:instance=0", "bbob-f3-10:seed=2", "bbob-f25-10"})
    EXPECT_EQ(message_of(outline_problem, bad), error_of(bad)) << bad;
  // A family without an outline is built: the robot keeps its canonical id.
  EXPECT_EQ(outline_problem("robot-apr20-case2:grid=5,arctan=geometric").id,
            make_problem("robot-apr20-case2:grid=5,arctan=geometric").id);
  EXPECT_EQ(outline_problem("rastrigin-10").best_known_value, 0.0);
}

// Large dimensions are working problems: RR-6829 puts f_opt at x_opt whatever D. f10 (one
// rotation) at the largest accepted, f15 and f24 (two rotations and their product) at 200.
TEST(Bbob, LargeDimensionsHaveTheirOptimumAtXopt) {
  for (const auto& [function, dimension] :
       std::vector<std::pair<int, std::size_t>>{{10, kBbobMaxDimension}, {15, 200}, {24, 200}}) {
    const Problem problem =
        make_problem("bbob-f" + std::to_string(function) + "-" + std::to_string(dimension));
    ASSERT_EQ(problem.dimension(), dimension);
    const double at_optimum = problem.objective(problem.best_known->x);
    EXPECT_NEAR(at_optimum, problem.best_known->value, 1e-9) << "f" << function;
    EXPECT_GT(problem.objective(std::vector<double>(dimension, 1.0)), at_optimum);
  }
}

TEST(Bbob, InstancesDiffer) {
  const Problem a = make_problem("bbob-f10-5:instance=1");
  const Problem b = make_problem("bbob-f10-5:instance=2");
  EXPECT_NE(a.best_known->x, b.best_known->x);
  EXPECT_NE(a.best_known->value, b.best_known->value);
}

}  // namespace
}  // namespace gfo
