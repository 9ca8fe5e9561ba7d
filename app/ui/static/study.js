// /ui/studies/{id}: progress while it runs (polled), then its plots, results and CSV.

import * as api from "./api.js";
import { $, download, el, facts, itemId, keepLoading, plotFigure, showProblem, status } from "./dom.js";
import { duration, format, timestamp, unitLabel, unitSystem, withUnit } from "./format.js";

const POLL_SECONDS = 1;
const TABLE_ROWS = 100;
const studyId = itemId();

function axisText(axis) {
  const values = axis.values;
  const span = values.length === 1 ? withUnit(values[0], axis.unit)
    : `${withUnit(values[0], axis.unit)} … ${withUnit(values[values.length - 1], axis.unit)}`;
  return `${span} (${values.length} values)`;
}

function showFacts(study) {
  const options = study.options;
  const pairs = [["Kind", study.kind], ["Submitted", timestamp(study.created_at)],
                 ["Combine", study.combine]];
  study.axes.forEach((axis) => pairs.push([axis.field, axisText(axis)]));
  const stability = options.stability;
  if (study.kind !== "curving" && stability) {
    pairs.push(["Stability", stability.method === "nonlinear" ? "nonlinear"
      : `linear, ${stability.model || "the family's model"}`]);
  }
  const curve = api.studyCurve(study);
  if (curve) pairs.push(["Curve", curve[0] === "text" ? curve[1] : format(...curve)]);
  $("#facts").replaceChildren(facts(pairs));
}

function showProgress(study) {
  const p = api.progress(study);
  const bar = $("#progress");
  bar.max = p.total;
  bar.value = p.done + p.failed;
  const left = p.secondsLeft != null ? `, about ${duration(p.secondsLeft)} left` : "";
  $("#progress-text").textContent =
    `${p.done} of ${p.total} points done${p.failed ? `, ${p.failed} failed` : ""}${left}`;
  $("#status").replaceChildren(status(study.status));
  $("#cancel").hidden = api.TERMINAL.has(study.status);
  $("#resume").hidden = study.status !== "cancelled";
  $("#csv").hidden = p.done + p.failed === 0;
}

function showResults(study) {
  const outputs = api.studyOutputs(study);
  $("#results thead").replaceChildren(el("tr", {}, el("th", {}, "#"),
    study.axes.map((a) => el("th", {}, `${a.field} [${unitLabel(a.unit)}]`)),
    outputs.map(([, label]) => el("th", {}, label)), el("th", {}, "error")));
  $("#results tbody").replaceChildren(...study.results.map((row) => el("tr", {},
    el("td", {}, row.index),
    study.axes.map((a) => el("td", {}, withUnit(row.point[a.field], ""))),
    outputs.map(([field, , kind]) => el("td", {}, format(kind, row[field]))),
    el("td", { class: "error-text" }, row.error || ""))));
  const shown = study.results.length;
  $("#results-note").textContent = shown < study.results_total
    ? `First ${shown} of ${study.results_total} rows; the CSV has them all.` : "";
}

async function showPlots(study) {
  const plots = await api.studyPlots(study);
  const figures = await Promise.all(plots.map(
    (plot) => plotFigure(api.withUnits(plot.path, unitSystem()), plot.name, plot.title)));
  const shown = figures.filter(Boolean);
  $("#plots").replaceChildren(...(shown.length ? shown
    : [el("p", { class: "hint" }, "This study has no plots (its table is the result).")]));
}

async function load() {
  const study = await api.getStudy(studyId, TABLE_ROWS);
  showFacts(study);
  showProgress(study);
  showResults(study);
  if (!api.TERMINAL.has(study.status)) return true;
  await showPlots(study);
  return false;
}

function act(action) {
  return () => action(studyId).then(reload).catch((error) => showProblem(error));
}

$("#cancel").addEventListener("click", act(api.cancelStudy));
$("#resume").addEventListener("click", act(api.resumeStudy));
$("#csv").addEventListener("click", () =>
  download(api.studyCsvPath(studyId, unitSystem()), `${studyId}.csv`).catch((error) => showProblem(error)));
const reload = keepLoading(load, POLL_SECONDS);
