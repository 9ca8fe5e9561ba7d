// The one module that knows the JSON API: URLs, the bearer token, request bodies and the
// fields read from responses. Pages use only what this exports, so an API change (e.g.
// analysis options nested under "options", result.type on every result) is made here.

const TOKEN_KEY = "raildyn.token";
export const TERMINAL = new Set(["succeeded", "failed", "cancelled"]);

/** Thrown on 401: the page asks for the token and retries. */
export class AuthError extends Error {}

/** A problem+json answer: `detail` and the per-field `errors` ({field, message}). */
export class ApiError extends Error {
  constructor(status, detail, errors) {
    super(detail);
    this.status = status;
    this.errors = errors || [];
  }
}

export function setToken(token) {
  sessionStorage.setItem(TOKEN_KEY, token);
}

async function call(path, { method = "GET", body } = {}) {
  const headers = { Accept: "application/json, application/problem+json, */*" };
  const token = sessionStorage.getItem(TOKEN_KEY);
  if (token) headers.Authorization = `Bearer ${token}`;
  if (body !== undefined) headers["Content-Type"] = "application/json";
  const response = await fetch(path, {
    method, headers, body: body === undefined ? undefined : JSON.stringify(body),
  });
  if (response.status === 401) throw new AuthError("this server needs its API token");
  if (!response.ok) {
    let problem = {};
    try { problem = await response.json(); } catch { /* not problem+json */ }
    throw new ApiError(response.status, problem.detail || `${response.status} ${response.statusText}`,
                       problem.errors);
  }
  return response;
}

const json = async (path, options) => (await call(path, options)).json();
const id = (value) => encodeURIComponent(value);

// ---- reading -------------------------------------------------------------------------

export const listPresets = () => json("/presets");
export const getPreset = (name) => json(`/presets/${id(name)}`);
export const listStudies = () => json("/studies?limit=50").then((page) => page.items);
export const listAnalyses = () => json("/analyses?limit=50").then((page) => page.items);
/** A study with (at most) its first `rows` result rows. */
export const getStudy = (studyId, rows) => json(`/studies/${id(studyId)}?limit=${rows}`);
export const getAnalysis = (analysisId) => json(`/analyses/${id(analysisId)}`);
export const cancelStudy = (studyId) => json(`/studies/${id(studyId)}/cancel`, { method: "POST" });
export const resumeStudy = (studyId) => json(`/studies/${id(studyId)}/resume`, { method: "POST" });
export const cancelAnalysis = (analysisId) =>
  json(`/analyses/${id(analysisId)}/cancel`, { method: "POST" });

/** Bytes of a plot or a CSV (fetched, not linked, so that the bearer header goes along). */
export const blob = async (path) => (await call(path)).blob();
export const studyCsvPath = (studyId, units) => `/studies/${id(studyId)}/results.csv?units=${units}`;
/** The plots a study has (GET /studies/{id}/plots): [{name, title, path}], `path` without the
 * units. */
export async function studyPlots(study) {
  const listing = await json(`/studies/${id(study.id)}/plots`);
  return listing.plots.map((plot) => ({ name: plot.name, title: plot.title, path: plot.url }));
}

/** "stability.linear", "stability.nonlinear" or "curving" (result.type where the API gives
 * it; otherwise told from the kind and the fields). */
export function resultType(analysis) {
  const result = analysis.result;
  if (!result) return null;
  if (result.type) return result.type;
  if (analysis.kind === "curving") return "curving";
  return "branch" in result ? "stability.nonlinear" : "stability.linear";
}

/** The plots of an analysis's result (GET /analyses/{id}/plots): [{name, title, path}],
 * `path` without the units. */
export async function analysisPlots(analysis) {
  const listing = await json(`/analyses/${id(analysis.id)}/plots`);
  return listing.plots.map((plot) => ({ name: plot.name, title: plot.title, path: plot.url }));
}

export const withUnits = (path, units) => `${path}?units=${units}`;

/** True when the result follows its named modes over the scan (result.tracked_modes). */
export const namesModes = (result) => Array.isArray(result.tracked_modes) && result.tracked_modes.length > 0;

/** The tracked mode whose zero-damping crossing is the critical speed, when the result
 * names its modes (result.tracked_modes); null otherwise. */
export function huntingMode(result) {
  const modes = (result.tracked_modes || []).filter((m) => m.critical_speed != null);
  if (result.critical_speed == null || modes.length === 0) return null;
  const gap = (m) => Math.abs(m.critical_speed - result.critical_speed);
  return modes.reduce((best, m) => (gap(m) < gap(best) ? m : best));
}

/** Headline numbers of an analysis as [label, quantity kind, SI value] (see format.js). */
export function headline(analysis) {
  const r = analysis.result;
  switch (resultType(analysis)) {
    case "stability.linear": {
      const mode = huntingMode(r);
      return [
        r.critical_speed == null ? ["Critical speed", "text", "none in the scan (stable)"]
          : ["Critical speed", "speed", r.critical_speed],
        ...(namesModes(r) ? [["Hunting mode", "text", mode ? mode.name : "none"]] : []),
        ["Frequency at critical", "frequency", r.frequency_at_critical],
        ["Stable up to", "speed", r.stable_up_to],
      ];
    }
    case "stability.nonlinear": {
      const other = r.coexisting;
      return [
        ["Nonlinear critical speed", "speed", r.critical_speed],
        ...(r.hunting_kind ? [["Hunting", "text", `${r.hunting_kind} hunting`]] : []),
        ["Linear critical speed (Hopf)", "speed", r.linear_critical_speed],
        ...(other ? [[`${other.kind} hunting below it, down to`, "speed", other.lowest_speed]]
          : []),
      ];
    }
    case "curving": {
      const front = truck(r, 0);
      return [
        ["Flanging-wheel work", "work", r.flanging_wheel_work],
        ["Front truck work", "work", r.total_work],
        ["Flanging-wheel L/V", "ratio", front.flangingLV],
        ["Lead angle of attack", "angle", front.leadAngleOfAttack],
      ];
    }
    default:
      return [];
  }
}

/** Summary of one truck of a curving result. */
export function truck(result, index) {
  const t = result.trucks[index];
  // wheels: 1L, 1R, 2L, 2R (, 3L, 3R); the lead wheelset's outer wheel flanges
  const flanging = t.wheels[result.outer_side === "right" ? 1 : 0];
  return {
    position: t.position,
    flangingWork: t.flanging_wheel_work,
    totalWork: t.total_work,
    power: t.power,
    flangingLV: flanging.l_over_v,
    nadalLimit: flanging.nadal_limit,
    leadAngleOfAttack: t.wheelsets[0].angle_of_attack,
    // the truck's last wheelset (the third of a six-axle locomotive's truck)
    trailAngleOfAttack: t.wheelsets[t.wheelsets.length - 1].angle_of_attack,
  };
}

/** The curve of a curving result: [label, quantity kind, SI value]. */
export const curve = (r) => [
  ["Radius", "length", r.radius],
  ["Direction", "text", r.direction === "left" ? "left-hand" : "right-hand"],
  ["Degree of curve", "degrees", r.degree_of_curve],
  ["Speed", "speed", r.speed],
  ["Cant deficiency", "angle", r.cant_deficiency],
];

/** The number a list shows for an analysis summary (GET /analyses: result_type and the
 * headline numbers, no result). */
export function listHeadline(summary) {
  const h = summary.headline;
  if (!h) return null;
  switch (summary.result_type) {
    case "stability.linear":
      return h.critical_speed == null ? ["Critical speed", "text", "none in the scan (stable)"]
        : ["Critical speed", "speed", h.critical_speed];
    case "stability.nonlinear":
      return ["Nonlinear critical speed", "speed", h.critical_speed];
    case "curving":
      return ["Flanging-wheel work", "work", h.flanging_wheel_work];
    default:
      return null;
  }
}

/** Study progress: {done, failed, total, secondsLeft}. */
export function progress(study) {
  const p = study.progress;
  return { done: p.done, failed: p.failed, total: p.total, secondsLeft: p.seconds_left };
}

const CURVE_AXES = new Set(["curve.degree_of_curve", "curve.radius"]);

/** The curve of a study's points as [quantity kind, value] (format.js; "text" for words):
 * the axis that varies it when there is one (it overrides options.curving), tangent track,
 * the degree of curve or the radius; null for a study without curving. */
export function studyCurve(study) {
  const c = study.options && study.options.curving;
  if (!c) return null;
  const axis = study.axes.find((a) => CURVE_AXES.has(a.field));
  if (axis) return ["text", `varied by the ${axis.field} axis`];
  if (c.degree_of_curve === 0) return ["text", "tangent track"];
  return c.degree_of_curve != null ? ["degrees", c.degree_of_curve] : ["length", c.radius];
}

/** Varied fields of a study (list summary or full study). */
export const studyFields = (study) => study.fields || study.axes.map((a) => a.field);

/** Output columns of a study's results table: [row field, label, quantity kind]. */
export function studyOutputs(study) {
  const nonlinear = study.options && study.options.stability
    && study.options.stability.method === "nonlinear";
  const stability = nonlinear
    ? [["critical_speed", "critical speed", "speed"],
       ["linear_critical_speed", "Hopf point", "speed"],
       ["truck_hunting_speed", "truck hunting down to", "speed"],
       ["body_hunting_speed", "body hunting down to", "speed"]]
    : [["critical_speed", "critical speed", "speed"],
       ["frequency_at_critical", "frequency", "frequency"]];
  const curving = [["flanging_wheel_work", "flanging-wheel work", "work"],
                   ["total_work", "front truck work", "work"],
                   ["flanging_wheel_l_over_v", "flanging-wheel L/V", "ratio"],
                   ["lead_angle_of_attack", "lead angle of attack", "angle"]];
  return { stability, curving, tradeoff: [...stability, ...curving],
           target: [["solved_value", "solved value", "si"], ["critical_speed", "target", "speed"]],
         }[study.kind] || [];
}

// ---- submitting ----------------------------------------------------------------------

/** Drop empty form values ("" means "use the default"). */
function given(values) {
  return Object.fromEntries(Object.entries(values).filter(([, v]) => v !== "" && v != null));
}

/** "120" -> 120; "120 mph" stays a string, converted by the API. */
export function quantity(text) {
  const trimmed = String(text).trim();
  return /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(trimmed) ? Number(trimmed) : trimmed;
}

const vehicle = (v) => ({ preset: v.preset, overrides: v.overrides });
const optional = (text, read = quantity) => (text === "" || text == null ? "" : read(text));

/** Stability options (solver.stability.Options, or the nonlinear ones by `method`); the
 * speed grid only for a single analysis (studies bracket the crossing themselves). */
function stabilityOptions(v, withGrid) {
  if (v.method === "nonlinear") return { method: "nonlinear" };
  const grid = withGrid ? { speed_max: optional(v.speed_max), n_speeds: optional(v.n_speeds, Number) }
    : {};
  return given({ method: "linear", model: v.model, ...grid });
}

/** The curve and running condition (solver.curving.CurveCondition). */
const curveCondition = (v) => given({
  degree_of_curve: optional(v.degree_of_curve), radius: optional(v.radius),
  speed: optional(v.speed), cant_deficiency: optional(v.cant_deficiency),
  superelevation: optional(v.superelevation) });

/** POST /analyses/stability from the form values. */
export const submitStability = (v) => json("/analyses/stability", {
  method: "POST", body: { ...vehicle(v), options: stabilityOptions(v, true) } });

/** POST /analyses/curving from the form values. */
export const submitCurving = (v) => json("/analyses/curving", {
  method: "POST", body: { ...vehicle(v), options: curveCondition(v) } });

/** POST /studies from the form values: one or two range axes. */
export function submitStudy(v) {
  const options = {};
  if (v.study_kind !== "curving") options.stability = stabilityOptions(v, false);
  if (v.study_kind !== "stability") options.curving = curveCondition(v);
  const body = { kind: v.study_kind, base: vehicle(v), combine: v.combine, options,
                 axes: v.axes.map((a) => ({ field: a.field, start: quantity(a.start),
                                            stop: quantity(a.stop), num: Number(a.num),
                                            spacing: a.spacing })) };
  return json("/studies", { method: "POST", body });
}
