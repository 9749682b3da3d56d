#include "staralgo/planner/pictures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include "staralgo/model/unit_catalog.h"
#include "staralgo/planner/match_stats.h"

namespace staralgo::planner {

namespace {

constexpr const char* kOwn = "#2166ac";    // blue: the planning side / player A
constexpr const char* kEnemy = "#b2182b";  // red: the enemy / player B
constexpr const char* kInk = "#333333";
constexpr double kPi = 3.14159265358979323846;

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// Map pixels to picture pixels: the map fitted into a box of `width` at (x0, y0).
struct MapFrame {
  double scale = 1, x0 = 0, y0 = 0;
  double w = 0, h = 0;
  MapFrame(const model::RegionGraph& g, double width, double x_off, double y_off) {
    double mw = g.map_width_px(), mh = g.map_height_px();
    if (mw <= 0 || mh <= 0) {  // a graph without map size: the regions' extent
      for (const auto& r : g.regions())
        mw = std::max(mw, static_cast<double>(r.center.x) + 64), mh = std::max(mh, static_cast<double>(r.center.y) + 64);
    }
    mw = std::max(mw, 1.0), mh = std::max(mh, 1.0);
    scale = width / mw;
    x0 = x_off, y0 = y_off;
    w = width, h = mh * scale;
  }
  double x(float px) const { return x0 + static_cast<double>(px) * scale; }
  double y(float py) const { return y0 + static_cast<double>(py) * scale; }
};

// The region graph as a background: passages as lines through their chokepoints, regions as
// pale discs with their ids, start locations as squares.
std::string draw_map(const model::RegionGraph& g, const MapFrame& f) {
  std::string out = fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#f4f4f0\" stroke=\"#ccc\"/>\n", f.x0,
                                f.y0, f.w, f.h);
  out += "<g class=\"map\">\n";
  for (const auto& c : g.chokepoints()) {
    const auto& a = g.region(c.a).center;
    const auto& b = g.region(c.b).center;
    out += fmt::format("<polyline points=\"{:.1f},{:.1f} {:.1f},{:.1f} {:.1f},{:.1f}\" fill=\"none\" stroke=\"#c8c8c0\" stroke-width=\"3\"/>\n",
                       f.x(a.x), f.y(a.y), f.x(c.center.x), f.y(c.center.y), f.x(b.x), f.y(b.y));
  }
  for (const auto& r : g.regions()) {
    const double rad = std::clamp(std::sqrt(static_cast<double>(std::max(0.0f, r.size_px2)) / kPi) * f.scale * 0.35, 5.0, 22.0);
    out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"#e2e2da\" stroke=\"#b8b8b0\"/>\n", f.x(r.center.x), f.y(r.center.y), rad);
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"8\" fill=\"#999\" text-anchor=\"middle\">{}</text>\n", f.x(r.center.x),
                       f.y(r.center.y) + rad + 8, r.id);
    for (const auto& b : r.bases)
      if (b.is_start)
        out += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"9\" height=\"7\" fill=\"none\" stroke=\"#8c6d1f\" stroke-width=\"1.5\"/>\n",
                           f.x(b.position.x) - 4.5, f.y(b.position.y) - 3.5);
  }
  out += "</g>\n";
  return out;
}

// Markers in one region spread on a small ring around its centre, so they do not cover each other:
// count() every marker first, then place() each.
struct Spread {
  std::vector<std::pair<RegionId, int>> total, placed;  // region, markers
  static int& slot(std::vector<std::pair<RegionId, int>>& v, RegionId r) {
    for (auto& [reg, n] : v)
      if (reg == r) return n;
    return v.emplace_back(r, 0).second;
  }
  void count(RegionId r) { ++slot(total, r); }
  std::pair<double, double> place(RegionId r, const model::RegionGraph& g, const MapFrame& f) {
    const int k = slot(placed, r)++, n = slot(total, r);
    const auto& c = g.region(r).center;
    if (n <= 1) return {f.x(c.x), f.y(c.y)};
    const double a = 2 * kPi * k / n - kPi / 2, d = 14;
    return {f.x(c.x) + d * std::cos(a), f.y(c.y) + d * std::sin(a)};
  }
};

double pool_of(const UnitObservation& u) {
  const model::UnitCatalog& cat = model::UnitCatalog::standard();
  const model::UnitType* t = u.type_id >= 0 && cat.contains(u.type_id) ? &cat.type(static_cast<UnitTypeId>(u.type_id)) : cat.find(u.type);
  if (!t) return 0;
  const double hp = static_cast<double>(u.hit_points.value_or(static_cast<float>(t->hit_points))) +
                    static_cast<double>(u.shields.value_or(static_cast<float>(t->shields)));
  return std::max(0, u.count) * std::max(1.0, hp);
}

RegionId region_of(const model::RegionGraph& g, const UnitObservation& u) {
  if (u.region != kNoRegion && u.region < g.size()) return u.region;
  if (u.position) return g.nearest_region(*u.position);
  return kNoRegion;
}

double marker_radius(double pool) { return std::clamp(std::sqrt(pool) / 4.0, 4.0, 22.0); }

std::string header(double w, double h, const std::string& title) {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\" "
      "font-family=\"DejaVu Sans, Arial, sans-serif\">\n<title>{}</title>\n"
      "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" markerHeight=\"7\" orient=\"auto-start-reverse\">"
      "<path d=\"M 0 0 L 10 5 L 0 10 z\" fill=\"{}\"/></marker></defs>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      w, h, w, h, escape(title), kOwn);
}

}  // namespace

std::string render_plan_svg(const model::RegionGraph& graph, const Snapshot& snapshot, const Plan& plan) {
  const double width = 720;
  const MapFrame f(graph, width - 20, 10, 70);
  std::string out = header(width, f.h + 80, fmt::format("{} plan at frame {}", plan.algorithm, snapshot.frame));
  out += fmt::format("<text x=\"10\" y=\"20\" font-size=\"14\" fill=\"{}\">{} — {} at frame {}: {} squads, value {:+.2f}</text>\n", kInk,
                     escape(graph.map_name()), escape(plan.algorithm), snapshot.frame, snapshot.squads.size(), plan.value);
  // Legend.
  out += fmt::format(
      "<g font-size=\"10\" fill=\"{0}\"><circle cx=\"16\" cy=\"40\" r=\"6\" fill=\"{1}\" fill-opacity=\"0.75\"/><text x=\"26\" y=\"44\">own squad "
      "(area ~ hit points)</text><circle cx=\"186\" cy=\"40\" r=\"6\" fill=\"{2}\" fill-opacity=\"0.75\"/><text x=\"196\" y=\"44\">enemies "
      "known</text><line x1=\"290\" y1=\"40\" x2=\"320\" y2=\"40\" stroke=\"{1}\" stroke-width=\"2\" marker-end=\"url(#arrow)\"/><text x=\"326\" "
      "y=\"44\">move / retreat</text><circle cx=\"428\" cy=\"40\" r=\"7\" fill=\"none\" stroke=\"{0}\" stroke-width=\"2\"/><text x=\"440\" "
      "y=\"44\">attack</text><rect x=\"490\" y=\"35\" width=\"9\" height=\"9\" fill=\"none\" stroke=\"{0}\" stroke-width=\"1.5\"/><text x=\"504\" "
      "y=\"44\">hold</text><rect x=\"540\" y=\"36\" width=\"9\" height=\"7\" fill=\"none\" stroke=\"#8c6d1f\" stroke-width=\"1.5\"/><text "
      "x=\"554\" y=\"44\">start location</text></g>\n",
      kInk, kOwn, kEnemy);
  out += draw_map(graph, f);

  // Where each squad stands (its strongest unit's region) and how strong it is.
  struct Marker {
    RegionId region = kNoRegion;
    double pool = 0;
    double x = 0, y = 0;
  };
  std::vector<Marker> squads(snapshot.squads.size());
  Spread spread;
  for (std::size_t i = 0; i < snapshot.squads.size(); ++i) {
    double best = -1;
    for (const auto& u : snapshot.squads[i].units) {
      const double p = pool_of(u);
      squads[i].pool += p;
      if (p > best) best = p, squads[i].region = region_of(graph, u);
    }
    if (squads[i].region != kNoRegion) spread.count(squads[i].region);
  }
  // Enemies: one marker per region they are in, summed.
  std::vector<Marker> enemies;
  for (const auto& u : snapshot.enemies) {
    const RegionId r = region_of(graph, u);
    if (r == kNoRegion) continue;
    auto it = std::find_if(enemies.begin(), enemies.end(), [&](const Marker& m) { return m.region == r; });
    if (it == enemies.end()) {
      enemies.push_back({r, 0, 0, 0});
      spread.count(r);
      it = enemies.end() - 1;
    }
    it->pool += pool_of(u);
  }
  for (auto& e : enemies) {
    std::tie(e.x, e.y) = spread.place(e.region, graph, f);
    out += fmt::format("<circle class=\"enemy\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"{}\" fill-opacity=\"0.7\" stroke=\"white\"/>\n",
                       e.x, e.y, marker_radius(e.pool), kEnemy);
  }
  for (auto& q : squads)
    if (q.region != kNoRegion) std::tie(q.x, q.y) = spread.place(q.region, graph, f);
  // Orders first, so the squads' discs and labels stay on top.
  std::string orders, discs;
  for (const SquadOrder& o : plan.orders) {
    std::size_t i = 0;
    while (i < snapshot.squads.size() && snapshot.squads[i].id != o.squad) ++i;
    if (i == snapshot.squads.size() || squads[i].region == kNoRegion) continue;
    const Marker& q = squads[i];
    const double rad = marker_radius(q.pool);
    if ((o.order == model::Order::kMove || o.order == model::Order::kRetreat) && o.target_region != kNoRegion && o.target_region < graph.size()) {
      const auto& t = graph.region(o.target_region).center;
      std::string pts = fmt::format("{:.1f},{:.1f}", q.x, q.y);
      if (o.via.x != 0 || o.via.y != 0) pts += fmt::format(" {:.1f},{:.1f}", f.x(o.via.x), f.y(o.via.y));
      pts += fmt::format(" {:.1f},{:.1f}", f.x(t.x), f.y(t.y));
      orders += fmt::format("<polyline class=\"order-move\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2.5\"{} marker-end=\"url(#arrow)\"/>\n",
                            pts, kOwn, o.order == model::Order::kRetreat ? " stroke-dasharray=\"5 3\"" : "");
    } else if (o.order == model::Order::kAttack) {
      orders += fmt::format("<circle class=\"order-attack\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n",
                            q.x, q.y, rad + 4, kInk);
    } else {
      orders += fmt::format("<rect class=\"order-hold\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"/>\n",
                            q.x - rad - 3, q.y - rad - 3, 2 * rad + 6, 2 * rad + 6, kInk);
    }
    const std::string label = o.script.empty() ? fmt::format("{}", o.squad) : fmt::format("{} {}", o.squad, o.script);
    discs += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"10\" fill=\"{}\" stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">{}</text>\n",
                         q.x + rad + 3, q.y - 2, kInk, escape(label));
  }
  for (std::size_t i = 0; i < squads.size(); ++i)
    if (squads[i].region != kNoRegion)
      discs = fmt::format("<circle class=\"squad\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"{}\" fill-opacity=\"0.8\" stroke=\"white\"/>\n",
                          squads[i].x, squads[i].y, marker_radius(squads[i].pool), kOwn) +
              discs;
  out += orders + discs + "</svg>\n";
  return out;
}

std::string render_game_svg(const model::RegionGraph& graph, const GameRecord& game, const std::string& a, const std::string& b) {
  const double width = 720, chart_h = 200, top = 50;
  const MapFrame f(graph, width - 20, 10, top + chart_h + 60);
  std::string out = header(width, f.y0 + f.h + 10, fmt::format("{} seed {}", game.scenario, game.seed));
  const std::string result = game.winner == 0 ? "A wins" : game.winner == 1 ? "B wins" : "draw";
  out += fmt::format("<text x=\"10\" y=\"20\" font-size=\"14\" fill=\"{}\">{} (seed {}, A on side {}): {}{}, balance {:+.2f}</text>\n", kInk,
                     escape(game.scenario), game.seed, game.a_side, result, game.by_limit ? " at the frame limit" : "", game.balance_a);
  out += fmt::format("<g font-size=\"11\"><rect x=\"10\" y=\"30\" width=\"14\" height=\"4\" fill=\"{}\"/><text x=\"30\" y=\"36\" fill=\"{}\">A: {}</text>"
                     "<line x1=\"300\" y1=\"32\" x2=\"316\" y2=\"32\" stroke=\"{}\" stroke-width=\"3\" stroke-dasharray=\"7 4\"/><text x=\"320\" y=\"36\" fill=\"{}\">B: {}</text>"
                     "<rect x=\"560\" y=\"27\" width=\"14\" height=\"10\" fill=\"#fdd49e\"/><text x=\"580\" y=\"36\" fill=\"{}\">fighting</text></g>\n",
                     kOwn, kInk, escape(a), kEnemy, kInk, escape(b), kInk);
  const double x0 = 50, x1 = width - 20, y0 = top, y1 = top + chart_h;
  out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#ccc\"/>\n", x0, y0, x1 - x0, y1 - y0);
  if (game.timeline.size() >= 2) {
    const Frame fa = game.timeline.front().frame, fb = std::max(game.timeline.back().frame, fa + 1);
    float vmax = 1;
    for (const auto& t : game.timeline) vmax = std::max({vmax, t.value[0], t.value[1]});
    auto X = [&](Frame fr) { return x0 + (x1 - x0) * (fr - fa) / static_cast<double>(fb - fa); };
    auto Y = [&](float v) { return y1 - (y1 - y0) * static_cast<double>(v) / static_cast<double>(vmax); };
    // Fights: shaded spans of consecutive points in contact.
    for (std::size_t i = 0; i + 1 < game.timeline.size(); ++i)
      if (game.timeline[i].fighting)
        out += fmt::format("<rect class=\"fight\" x=\"{:.1f}\" y=\"{}\" width=\"{:.1f}\" height=\"{}\" fill=\"#fdd49e\"/>\n", X(game.timeline[i].frame),
                           y0, std::max(0.5, X(game.timeline[i + 1].frame) - X(game.timeline[i].frame)), y1 - y0);
    for (int side = 0; side < 2; ++side) {
      std::string pts;
      for (const auto& t : game.timeline) pts += fmt::format("{:.1f},{:.1f} ", X(t.frame), Y(t.value[side]));
      // B dashed over A solid: in a mirror both lines coincide until the first fight.
      out += fmt::format("<polyline class=\"value-{}\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"{}/>\n", side ? "b" : "a", pts,
                         side ? kEnemy : kOwn, side ? " stroke-dasharray=\"7 4\"" : "");
    }
    // Axes: minutes of game time, army value (destroy score).
    const double minutes = (fb - fa) / (24.0 * 60.0);
    const int step = minutes > 12 ? 2 : 1;
    for (int m = 0; m <= static_cast<int>(minutes); m += step)
      out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"10\" fill=\"{}\" text-anchor=\"middle\">{}</text>\n", X(fa + m * 24 * 60),
                         y1 + 13, kInk, m);
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"10\" fill=\"{}\" text-anchor=\"middle\">minutes of game time</text>\n",
                       (x0 + x1) / 2, y1 + 27, kInk);
    out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"10\" fill=\"{}\" text-anchor=\"end\">{:.0f}</text>\n", x0 - 4, y0 + 8, kInk, vmax);
    out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"10\" fill=\"{}\" text-anchor=\"end\">0</text>\n", x0 - 4, y1, kInk);
    out += fmt::format("<text x=\"14\" y=\"{:.1f}\" font-size=\"10\" fill=\"{}\" transform=\"rotate(-90 14 {:.1f})\" text-anchor=\"middle\">army "
                       "value</text>\n",
                       (y0 + y1) / 2, kInk, (y0 + y1) / 2);
  }
  const Frame played = game.frames;
  out += fmt::format("<text x=\"10\" y=\"{:.1f}\" font-size=\"12\" fill=\"{}\">The last frame, after {}:{:02} of game time (frame {}): "
                     "A blue, B red, disc area by army value</text>\n",
                     f.y0 - 8, kInk, played / (24 * 60), played / 24 % 60, game.timeline.empty() ? 0 : game.timeline.back().frame);
  out += draw_map(graph, f);
  // The final world: one disc per player and region, area by value.
  struct Cell {
    int player;
    RegionId region;
    double value;
  };
  std::vector<Cell> cells;
  Spread spread;
  const model::UnitCatalog& cat = model::UnitCatalog::standard();
  for (const auto& g : game.final_groups) {
    if (g.region >= graph.size()) continue;
    const double v = g.count * std::max(1, cat.type(g.type).destroy_score);
    auto it = std::find_if(cells.begin(), cells.end(), [&](const Cell& c) { return c.player == g.player && c.region == g.region; });
    if (it == cells.end()) {
      cells.push_back({g.player, g.region, 0});
      spread.count(g.region);
      it = cells.end() - 1;
    }
    it->value += v;
  }
  for (const auto& c : cells) {
    const auto [x, y] = spread.place(c.region, graph, f);
    out += fmt::format("<circle class=\"final-{}\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"{}\" fill-opacity=\"0.75\" stroke=\"white\"/>\n",
                       c.player ? "b" : "a", x, y, std::clamp(std::sqrt(c.value) / 6.0, 4.0, 22.0), c.player ? kEnemy : kOwn);
  }
  out += "</svg>\n";
  return out;
}

std::string render_match_svg(const MatchResult& r, const std::string& a, const std::string& b) {
  const double width = 720, x0 = 50, x1 = width - 20, y0 = 60, y1 = 300;
  std::string out = header(width, 345, fmt::format("{} vs {}", a, b));
  out += fmt::format("<text x=\"10\" y=\"20\" font-size=\"14\" fill=\"{}\">A = {} vs B = {}: {} games, A {} / B {} / draws {}</text>\n", kInk,
                     escape(a), escape(b), r.games, r.a_wins, r.b_wins, r.draws);
  out += fmt::format("<text x=\"10\" y=\"40\" font-size=\"12\" fill=\"{}\">score {:.3f} (Wilson 95% {:.3f}–{:.3f}), Elo {:+.0f} ({:+.0f}…{:+.0f}), "
                     "pairs {:.3f} ({:.3f}–{:.3f}), SPRT: {}</text>\n",
                     kInk, r.score_a, r.ci95_low, r.ci95_high, r.elo, r.elo_low, r.elo_high, r.paired.mean, r.paired.ci95.low,
                     r.paired.ci95.high, r.sprt.verdict);
  out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#ccc\"/>\n", x0, y0, x1 - x0, y1 - y0);
  auto Y = [&](double s) { return y1 - (y1 - y0) * s; };
  out += fmt::format("<line x1=\"{}\" y1=\"{:.1f}\" x2=\"{}\" y2=\"{:.1f}\" stroke=\"#999\" stroke-dasharray=\"4 3\"/>\n", x0, Y(0.5), x1, Y(0.5));
  for (double s : {0.0, 0.25, 0.5, 0.75, 1.0})
    out += fmt::format("<text x=\"{}\" y=\"{:.1f}\" font-size=\"10\" fill=\"{}\" text-anchor=\"end\">{:.2f}</text>\n", x0 - 4, Y(s) + 4, kInk, s);
  const int n = static_cast<int>(r.records.size());
  if (n > 0) {
    auto X = [&](int i) { return x0 + (x1 - x0) * (n == 1 ? 0.5 : (i - 1) / static_cast<double>(n - 1)); };
    std::string line, upper, lower;
    double points = 0;
    std::vector<std::pair<double, double>> band;
    for (int i = 1; i <= n; ++i) {
      const auto& g = r.records[static_cast<std::size_t>(i - 1)];
      points += g.winner == 0 ? 1.0 : g.winner == 1 ? 0.0 : 0.5;
      const Interval ci = wilson_interval(points, i);
      band.emplace_back(ci.low, ci.high);
      line += fmt::format("{:.1f},{:.1f} ", X(i), Y(points / i));
    }
    std::string poly;
    for (int i = 1; i <= n; ++i) poly += fmt::format("{:.1f},{:.1f} ", X(i), Y(band[static_cast<std::size_t>(i - 1)].second));
    for (int i = n; i >= 1; --i) poly += fmt::format("{:.1f},{:.1f} ", X(i), Y(band[static_cast<std::size_t>(i - 1)].first));
    out += fmt::format("<polygon class=\"band\" points=\"{}\" fill=\"#9ecae1\" fill-opacity=\"0.5\"/>\n", poly);
    out += fmt::format("<polyline class=\"score\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n", line, kOwn);
    if (n <= 60) {  // one dot per game while they stay apart
      double pts = 0;
      for (int i = 1; i <= n; ++i) {
        const auto& g = r.records[static_cast<std::size_t>(i - 1)];
        pts += g.winner == 0 ? 1.0 : g.winner == 1 ? 0.0 : 0.5;
        out += fmt::format("<circle class=\"game\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"{}\"/>\n", X(i), Y(pts / i), kOwn);
      }
    }
    const int step = std::max(1, n / 10);
    for (int i = 1; i <= n; i += step)
      out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"10\" fill=\"{}\" text-anchor=\"middle\">{}</text>\n", X(i), y1 + 14, kInk, i);
  }
  out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\" fill=\"{}\" text-anchor=\"middle\">games played: A's running score and its "
                     "Wilson 95% band</text>\n",
                     (x0 + x1) / 2, y1 + 32, kInk);
  out += "</svg>\n";
  return out;
}

}  // namespace staralgo::planner
