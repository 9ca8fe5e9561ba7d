// Building the page. Text from the API or the user goes in only through textContent and
// attribute setters (never parsed as HTML), so a preset name, an override or an error message
// cannot inject markup.

import { ApiError, AuthError, blob, setToken } from "./api.js";
import { setUnitSystem, unitSystem } from "./format.js";

/** An element with attributes and children (strings become text nodes). */
export function el(tag, attributes = {}, ...children) {
  const node = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) {
    if (value === false || value == null) continue;
    if (name === "class") node.className = value;
    else if (name.startsWith("on")) node.addEventListener(name.slice(2), value);
    else node.setAttribute(name, value === true ? "" : value);
  }
  for (const child of children.flat()) {
    if (child == null) continue;
    node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
  return node;
}

export const $ = (selector) => document.querySelector(selector);
export const itemId = () => document.body.dataset.itemId;

export function status(state) {
  return el("span", { class: `status status-${state}` }, state);
}

/** A problem (message and per-field errors) into `target`, or the page notice. */
export function showProblem(error, target = $("#notice")) {
  target.replaceChildren(el("strong", {}, error.message));
  if (error instanceof ApiError && error.errors.length) {
    target.append(el("ul", {}, error.errors.map((e) => el("li", {}, el("code", {}, e.field), ": ", e.message))));
  }
  target.hidden = false;
}

export function clearNotice() {
  $("#notice").hidden = true;
}

/** A plot fetched with the token: a figure with the image, or nothing when the API says the
 * item has no such plot (409/404). */
export async function plotFigure(path, name, title = `${name} plot`) {
  try {
    const url = URL.createObjectURL(await blob(path));
    return el("figure", { class: "plot", "data-plot": name, "data-source": path },
              el("img", { src: url, alt: title, title }),
              el("figcaption", {}, title));
  } catch (error) {
    if (error instanceof ApiError && (error.status === 409 || error.status === 404)) return null;
    throw error;
  }
}

/** Download the bytes at `path` (fetched with the token) as `filename`. */
export async function download(path, filename) {
  const url = URL.createObjectURL(await blob(path));
  const link = el("a", { href: url, download: filename });
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** Run `load` now and again every `seconds` while it returns true (something is still
 * running). A 401 shows the token form, which runs `load` again once a token is given. */
export function keepLoading(load, seconds) {
  let timer = null;
  const run = async () => {
    clearTimeout(timer);
    try {
      const again = await load();
      clearNotice();
      if (again) timer = setTimeout(run, seconds * 1000);
    } catch (error) {
      if (error instanceof AuthError) askForToken(run);
      else showProblem(error);
    }
  };
  onUnitsChange(run);
  run();
  return run;
}

function askForToken(retry) {
  const form = $("#token-form");
  form.hidden = false;
  $("#token-input").focus();
  form.onsubmit = (event) => {
    event.preventDefault();
    setToken($("#token-input").value);
    form.hidden = true;
    retry();
  };
}

function onUnitsChange(reload) {
  const select = $("#units");
  select.value = unitSystem();
  select.onchange = () => {
    setUnitSystem(select.value);
    reload();
  };
}

/** A definition list of [label, text] pairs. */
export const facts = (pairs) => el("dl", {}, pairs.flatMap(([label, text]) => [el("dt", {}, label), el("dd", {}, text)]));
