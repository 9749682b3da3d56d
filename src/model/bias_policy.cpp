#include "staralgo/model/bias_policy.h"

#include <cmath>

namespace staralgo::model {

namespace {

constexpr double kPrior[18] = {0.245887296685, 0.803967696629, 0.059308694831, 0.164129987659, 0.0736248236953, 0.160191082803,
                               0.109700280526, 0.160504009164, 0.115416323166, 0.131375579598, 0.0890801506186, 0.325424657534,
                               0.111328762651, 0.159285714286, 0.219562155934, 0.310594464899, 0.198407960199, 0.234290001876};

// L[chosen][available], the original's published learned model (docs/algorithms.md, "The learned prior").
constexpr double kL[18][18] = {
    {1.0, 0.0, 0.170844789477, 0.192678850612, 0.0996280122918, 0.0393013100437, 0.0455550164429, 0.228853307456, 0.0180063615289, 0.0243139791903, 0.299207504448, 0.327403094506, 0.36799827484, 0.0786026200873, 0.0824303196938, 0.33403417974, 0.0755296781498, 0.0614049274894},
    {1.0, 0.769707821985, 0.230554221077, 0.183735860593, 0.166790409224, 0.0390007424553, 0.129405598987, 0.350133205223, 0.0750753373804, 0.0446346682972, 0.203170721055, 0.157880945102, 0.427916320915, 0.0680875223828, 0.122592479364, 0.310564702799, 0.184740358999, 0.0783508756606},
    {1.0, 0.288747346072, 1.0, 0.167728237792, 0.200636942675, 0.0817409766454, 0.067940552017, 0.267515923567, 0.0498938428875, 0.02016985138, 0.167728237792, 0.0944798301486, 0.376857749469, 0.0859872611465, 0.0477707006369, 0.171974522293, 0.0987261146497, 0.0774946921444},
    {1.0, 0.169590643275, 0.27485380117, 1.0, 0.146616541353, 0.0409356725146, 0.0426065162907, 0.103174603175, 0.0258980785297, 0.0108604845447, 0.224310776942, 0.0860484544695, 0.372180451128, 0.0451127819549, 0.0438596491228, 0.0584795321637, 0.0722639933166, 0.0238095238095},
    {1.0, 0.4687100894, 0.378033205619, 0.20945083014, 1.0, 0.0536398467433, 0.11877394636, 0.334610472542, 0.0485312899106, 0.0472541507024, 0.102171136654, 0.106002554278, 0.22349936143, 0.0446998722861, 0.0510855683269, 0.178799489144, 0.0446998722861, 0.0383141762452},
    {1.0, 0.186878727634, 0.141153081511, 0.155069582505, 0.13717693837, 1.0, 0.0258449304175, 0.109343936382, 0.0278330019881, 0.037773359841, 0.0735586481113, 0.0457256461233, 0.248508946322, 0.0974155069583, 0.0258449304175, 0.0636182902584, 0.037773359841, 0.0298210735586},
    {1.0, 0.516823687752, 0.176312247645, 0.102288021534, 0.197846567968, 0.0269179004038, 1.0, 0.189771197847, 0.0753701211306, 0.0296096904441, 0.165545087483, 0.0484522207268, 0.398384925976, 0.0659488559892, 0.0578734858681, 0.117092866756, 0.135935397039, 0.0619111709287},
    {1.0, 0.362260919212, 0.271767056808, 0.146731373109, 0.220382529261, 0.0342563516985, 0.069654581787, 1.0, 0.05795032829, 0.0251213245789, 0.216956894091, 0.0636597202398, 0.48073080217, 0.0471024835855, 0.0716528689695, 0.0879246360263, 0.137310876392, 0.0416785612332},
    {1.0, 0.688095238095, 0.161904761905, 0.119047619048, 0.138095238095, 0.0261904761905, 0.128571428571, 0.230952380952, 1.0, 0.0285714285714, 0.0380952380952, 0.0428571428571, 0.233333333333, 0.0214285714286, 0.0619047619048, 0.0761904761905, 0.0619047619048, 0.0380952380952},
    {1.0, 0.405882352941, 0.141176470588, 0.117647058824, 0.138235294118, 0.117647058824, 0.05, 0.194117647059, 0.0264705882353, 1.0, 0.0823529411765, 0.0411764705882, 0.361764705882, 0.138235294118, 0.0529411764706, 0.0882352941176, 0.138235294118, 0.0647058823529},
    {1.0, 0.288043478261, 0.1461352657, 0.117149758454, 0.0730676328502, 0.0175120772947, 0.0960144927536, 0.288043478261, 0.0157004830918, 0.0138888888889, 1.0, 0.1461352657, 0.239130434783, 0.0259661835749, 0.0718599033816, 0.210144927536, 0.0489130434783, 0.0175120772947},
    {1.0, 0.157770668463, 0.0843576359657, 0.0996800808217, 0.037548408823, 0.00724027614076, 0.0176797440647, 0.0560700454622, 0.00589324802155, 0.00420946287254, 0.274962114834, 1.0, 0.170904192625, 0.0235729920862, 0.0351911096144, 0.047819498232, 0.0267721838693, 0.0116181175282},
    {1.0, 0.521407624633, 0.270381231672, 0.253958944282, 0.132551319648, 0.041935483871, 0.130498533724, 0.43137829912, 0.0492668621701, 0.0375366568915, 0.110850439883, 0.106451612903, 1.0, 0.0648093841642, 0.0653958944282, 0.262170087977, 0.0618768328446, 0.0612903225806},
    {1.0, 0.226457399103, 0.0863228699552, 0.122197309417, 0.106502242152, 0.0560538116592, 0.0470852017937, 0.189461883408, 0.0134529147982, 0.0526905829596, 0.0964125560538, 0.113228699552, 0.403587443946, 1.0, 0.02466367713, 0.119955156951, 0.0392376681614, 0.0717488789238},
    {1.0, 0.424489795918, 0.174927113703, 0.11195335277, 0.110787172012, 0.0134110787172, 0.0903790087464, 0.258309037901, 0.0373177842566, 0.0227405247813, 0.225072886297, 0.11195335277, 0.322448979592, 0.0396501457726, 1.0, 0.127113702624, 0.0857142857143, 0.0268221574344},
    {1.0, 0.26052210975, 0.209376664891, 0.11294619073, 0.138652104422, 0.0247735748535, 0.0475492807672, 0.12799680341, 0.0307671816729, 0.0185135855088, 0.298614810868, 0.0929675013319, 0.436600958977, 0.0510122535962, 0.0620671283964, 1.0, 0.0965636654235, 0.0346297282898},
    {1.0, 0.558174523571, 0.226178535607, 0.193079237713, 0.12186559679, 0.0255767301906, 0.149949849549, 0.377131394183, 0.0672016048144, 0.0366098294885, 0.0787362086259, 0.110330992979, 0.316449348044, 0.0501504513541, 0.0707121364092, 0.196589769308, 1.0, 0.0336008024072},
    {1.0, 0.357085668535, 0.163330664532, 0.116092874299, 0.149719775821, 0.0656525220176, 0.0584467574059, 0.267413931145, 0.0536429143315, 0.062449959968, 0.0888710968775, 0.0920736589271, 0.493194555645, 0.154523618895, 0.031224979984, 0.147317854283, 0.0736589271417, 1.0}};

inline bool test_bit(const std::uint64_t* bits, RegionId r) noexcept { return (bits[r >> 6] >> (r & 63)) & 1; }
inline void set_bit(std::uint64_t* bits, RegionId r) noexcept { bits[r >> 6] |= std::uint64_t{1} << (r & 63); }

float base_distance(const ForwardModel& m, RegionId from, const RegionId* bases, int n) noexcept {
  float best = kUnreachable;
  for (int i = 0; i < n; ++i) best = std::min(best, m.graph().ground_distance(from, bases[i]));
  return best;
}

}  // namespace

void BiasPolicy::make_context(const ForwardModel& m, const GameState& s, Player p, Context& ctx) noexcept {
  ctx.player = p;
  ctx.model = &m;
  ctx.state = &s;
  for (auto& w : ctx.friend_regions) w = 0;
  for (auto& w : ctx.enemy_regions) w = 0;
  ctx.n_own_bases = ctx.n_enemy_bases = 0;
  for (const Group& g : s.groups()) {
    const bool mine = g.player == p;
    set_bit(mine ? ctx.friend_regions : ctx.enemy_regions, g.region);
    if (m.catalog().type(g.type).is_resource_depot) {
      if (mine && ctx.n_own_bases < 8) ctx.own_bases[ctx.n_own_bases++] = g.region;
      if (!mine && ctx.n_enemy_bases < 8) ctx.enemy_bases[ctx.n_enemy_bases++] = g.region;
    }
  }
}

int BiasPolicy::action_type(const Context& ctx, int group, const Action& a) noexcept {
  if (a.order == Order::kIdle) return 0;
  if (a.order == Order::kAttack) return 1;
  const GameState& s = *ctx.state;
  const Group& g = s.group(group);
  const RegionId r = a.target;
  bool to_friend = false;
  if (test_bit(ctx.friend_regions, r)) {
    // "some other group of P": g itself only counts when it is not the one in r.
    for (int i = 0; i < s.size() && !to_friend; ++i)
      to_friend = i != group && s.group(i).player == g.player && s.group(i).region == r;
  }
  const bool to_enemy = test_bit(ctx.enemy_regions, r);
  const ForwardModel& m = *ctx.model;
  const bool own = ctx.n_own_bases > 0 &&
                   base_distance(m, r, ctx.own_bases, ctx.n_own_bases) < base_distance(m, g.region, ctx.own_bases, ctx.n_own_bases);
  const bool enemy = ctx.n_enemy_bases > 0 &&
                     base_distance(m, r, ctx.enemy_bases, ctx.n_enemy_bases) < base_distance(m, g.region, ctx.enemy_bases, ctx.n_enemy_bases);
  return 2 + (to_friend << 3 | to_enemy << 2 | own << 1 | enemy);
}

void BiasPolicy::weights(const Context& ctx, const GroupChoice& c, float* out) noexcept {
  int type[kMaxActionsPerGroup];
  int count[kTypes] = {};
  bool present[kTypes] = {};
  for (int k = 0; k < c.n; ++k) {
    type[k] = action_type(ctx, c.group, c.actions[k]);
    ++count[type[k]];
    present[type[k]] = true;
  }
  double score[kTypes] = {};
  for (int t = 0; t < kTypes; ++t) {
    if (!present[t]) continue;
    double v = kPrior[t];
    for (int u = 0; u < kTypes; ++u) {
      if (present[u]) v *= kL[t][u];
      else if (u != 0) v *= 1.0 - kL[t][u];
    }
    score[t] = v;
  }
  float sum = 0;
  for (int k = 0; k < c.n; ++k) {
    out[k] = static_cast<float>(score[type[k]] / count[type[k]]);
    sum += out[k];
  }
  if (!(sum > 0))
    for (int k = 0; k < c.n; ++k) out[k] = 1.0f;  // degenerate tables: fall back to uniform
}

void BiasPolicy::sample(const Context& ctx, const ChoiceSet& c, Rng& rng, JointAction& out) noexcept {
  out.n = c.n;
  float w[kMaxActionsPerGroup];
  for (int i = 0; i < c.n; ++i) {
    if (c.choice[i].n == 1) {
      out.pick[i] = 0;
      continue;
    }
    weights(ctx, c.choice[i], w);
    float sum = 0;
    for (int k = 0; k < c.choice[i].n; ++k) sum += w[k];
    float x = static_cast<float>(rng.uniform()) * sum;
    int k = 0;
    for (; k + 1 < c.choice[i].n; ++k) {
      x -= w[k];
      if (x < 0) break;
    }
    out.pick[i] = static_cast<std::uint8_t>(k);
  }
}

void BiasPolicy::most_probable(const Context& ctx, const ChoiceSet& c, JointAction& out) noexcept {
  out.n = c.n;
  float w[kMaxActionsPerGroup];
  for (int i = 0; i < c.n; ++i) {
    weights(ctx, c.choice[i], w);
    int best = 0;
    for (int k = 1; k < c.choice[i].n; ++k)
      if (w[k] > w[best]) best = k;
    out.pick[i] = static_cast<std::uint8_t>(best);
  }
}

}  // namespace staralgo::model
