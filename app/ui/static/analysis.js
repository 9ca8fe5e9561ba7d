// /ui/analyses/{id}: status (polled until it ends), headline numbers, details and plots.

import * as api from "./api.js";
import { $, el, facts, itemId, keepLoading, plotFigure, showProblem, status } from "./dom.js";
import { format, optionsText, timestamp, unitSystem } from "./format.js";

const POLL_SECONDS = 1;
const analysisId = itemId();

function showFacts(analysis) {
  const options = optionsText(analysis.options);
  $("#facts").replaceChildren(facts([
    ["Kind", analysis.kind], ["Preset", analysis.preset || "spec"],
    ["Options", options.join(", ") || "defaults"],
    ["Submitted", timestamp(analysis.created_at)],
    ["Finished", analysis.finished_at ? timestamp(analysis.finished_at) : "—"],
  ]));
  $("#status").replaceChildren(status(analysis.status));
  $("#cancel").hidden = api.TERMINAL.has(analysis.status);
}

function showHeadline(analysis) {
  $("#headline").replaceChildren(...api.headline(analysis).map(([label, kind, value]) =>
    el("div", { class: "number" }, el("span", { class: "label" }, label),
       el("span", { class: "value" }, format(kind, value)))));
}

/** Modes that go unstable first (by critical speed), then the damped ones (least damped first). */
function byUrgency(a, b) {
  const speed = (m) => (m.critical_speed == null ? Infinity : m.critical_speed);
  return speed(a) - speed(b) || Math.min(...a.damping_ratio) - Math.min(...b.damping_ratio);
}

function modesTable(result) {
  const hunting = api.huntingMode(result);
  return el("table", { class: "results" },
    el("thead", {}, el("tr", {}, el("th", {}, "Mode"), el("th", {}, "Critical speed"),
                      el("th", {}, "Lowest damping ratio"))),
    el("tbody", {}, [...result.tracked_modes].sort(byUrgency).map((mode) => el("tr", { class: mode === hunting ? "hunting" : "" },
      el("td", {}, mode.name), el("td", {}, format("speed", mode.critical_speed)),
      el("td", {}, format("ratio", Math.min(...mode.damping_ratio)))))));
}

function trucksTable(result) {
  const rows = result.trucks.map((_, index) => api.truck(result, index));
  const cells = [["Flanging-wheel work", "work", "flangingWork"], ["Truck work", "work", "totalWork"],
                 ["Power", "power", "power"], ["Flanging-wheel L/V", "ratio", "flangingLV"],
                 ["Nadal limit", "ratio", "nadalLimit"],
                 ["Lead angle of attack", "angle", "leadAngleOfAttack"],
                 ["Trailing angle of attack", "angle", "trailAngleOfAttack"]];
  return el("table", { class: "results" },
    el("thead", {}, el("tr", {}, el("th", {}, ""), rows.map((t) => el("th", {}, `${t.position} truck`)))),
    el("tbody", {}, cells.map(([label, kind, key]) =>
      el("tr", {}, el("th", {}, label), rows.map((t) => el("td", {}, format(kind, t[key])))))));
}

function showDetails(analysis) {
  const result = analysis.result;
  const type = api.resultType(analysis);
  const parts = [];
  if (type === "stability.linear" && api.namesModes(result)) parts.push(el("h2", {}, "Modes"), modesTable(result));
  if (type === "curving") {
    parts.push(el("h2", {}, "Curve"), facts(api.curve(result).map(([l, k, v]) => [l, format(k, v)])),
               el("h2", {}, "Trucks"), trucksTable(result));
  }
  $("#details").replaceChildren(...parts);
}

function showError(analysis) {
  const box = $("#error");
  box.hidden = analysis.status !== "failed" || !analysis.error;
  if (box.hidden) return;
  const error = analysis.error;
  box.replaceChildren(el("strong", {}, `${error.type}: ${error.message}`),
    el("ul", {}, error.errors.map((e) => el("li", {}, el("code", {}, e.field), ": ", e.message))));
}

async function showPlots(analysis) {
  const plots = await api.analysisPlots(analysis);
  const figures = await Promise.all(plots.map(
    (plot) => plotFigure(api.withUnits(plot.path, unitSystem()), plot.name, plot.title)));
  $("#plots").replaceChildren(...figures.filter(Boolean));
}

async function load() {
  const analysis = await api.getAnalysis(analysisId);
  showFacts(analysis);
  showError(analysis);
  if (!api.TERMINAL.has(analysis.status)) return true;
  if (analysis.result) {
    showHeadline(analysis);
    showDetails(analysis);
    await showPlots(analysis);
  }
  return false;
}

$("#cancel").addEventListener("click", () =>
  api.cancelAnalysis(analysisId).then(reload).catch((error) => showProblem(error)));
const reload = keepLoading(load, POLL_SECONDS);
