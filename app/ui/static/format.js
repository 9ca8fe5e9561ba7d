// Numbers for reading: SI values from the API shown in the chosen unit system. JSON stays SI;
// only the display converts (the same factors as solver/units: 1 mph = 0.44704 m/s,
// 1 lbf = 4.4482216 N, 1 ft = 0.3048 m).

const UNITS_KEY = "raildyn.units";

export const unitSystem = () => localStorage.getItem(UNITS_KEY) || "si";
export const setUnitSystem = (system) => localStorage.setItem(UNITS_KEY, system);

const digits = (x, n = 3) => {
  if (x === 0) return "0";
  const magnitude = Math.abs(x);
  return magnitude >= 1e5 || magnitude < 1e-3 ? x.toExponential(n - 1) : String(Number(x.toPrecision(n)));
};

const FORMATS = {
  speed: {
    si: (v) => `${digits(v)} m/s (${digits(v * 3.6)} km/h)`,
    imperial: (v) => `${digits(v / 0.44704)} mph`,
  },
  frequency: { si: (v) => `${digits(v)} Hz`, imperial: (v) => `${digits(v)} Hz` },
  work: {  // frictional work per distance: N = J/m, lbf = ft·lbf/ft
    si: (v) => `${digits(v)} N (J/m)`,
    imperial: (v) => `${digits(v / 4.4482216)} ft·lbf/ft`,
  },
  power: { si: (v) => `${digits(v / 1000)} kW`, imperial: (v) => `${digits(v / 745.7)} hp` },
  angle: {
    si: (v) => `${digits(v * 1000)} mrad`,
    imperial: (v) => `${digits((v * 180) / Math.PI)} deg`,
  },
  degrees: { si: (v) => `${digits(v)} deg`, imperial: (v) => `${digits(v)} deg` },
  length: { si: (v) => `${digits(v)} m`, imperial: (v) => `${digits(v / 0.3048)} ft` },
  ratio: { si: (v) => digits(v), imperial: (v) => digits(v) },
  si: { si: (v) => digits(v, 4), imperial: (v) => digits(v, 4) },
};

/** A value of a quantity kind ("speed", "work", ...) as text; "—" when null. */
export function format(kind, value, system = unitSystem()) {
  if (value == null) return "—";
  if (kind === "text") return String(value);
  return FORMATS[kind][system](value);
}

const DIMENSIONLESS = new Set(["1", "dimensionless", "-", ""]);

/** A unit as a label: a dimensionless one is "-" (as in the plots, tables and CSV headers). */
export const unitLabel = (unit) => (DIMENSIONLESS.has(unit) ? "-" : unit);

/** A value with an explicit SI unit string from the API (axes): "1.46e+6 N/m"; no unit for a
 * dimensionless value. */
export const withUnit = (value, unit) =>
  `${digits(value, 4)} ${unitLabel(unit) === "-" ? "" : unit}`.trim();

/** Options as "name=value" text: nested groups (misalignment) as dotted names with only their
 * non-zero entries, nulls left out. */
export function optionsText(options, prefix = "") {
  return Object.entries(options).flatMap(([name, value]) => {
    if (value == null || (prefix && value === 0)) return [];
    if (typeof value === "object") return optionsText(value, `${prefix}${name}.`);
    return [`${prefix}${name}=${value}`];
  });
}

export function duration(seconds) {
  if (seconds == null) return "";
  if (seconds < 60) return `${Math.round(seconds)} s`;
  const minutes = Math.floor(seconds / 60);
  return `${minutes} min ${Math.round(seconds - 60 * minutes)} s`;
}

/** "2026-12-16 14:42:50 UTC" (unambiguous in every locale). */
export const timestamp = (iso) => `${new Date(iso).toISOString().slice(0, 19).replace("T", " ")} UTC`;
