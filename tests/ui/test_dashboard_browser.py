"""The dashboard end to end in a real headless Chromium against a real ``raildyn serve``:
give the token, submit a study from the form, watch it finish, see its plot, download its
CSV; submit an analysis and read its headline; no markup from user input; /docs offline."""

from __future__ import annotations

import csv
import io
import re
from collections.abc import Iterator
from pathlib import Path

import pytest

from tests.service.harness import Server, wait_until

pytestmark = [pytest.mark.browser, pytest.mark.slow]
TOKEN = "dashboard-test-token"
RUN_TIMEOUT_MS = 180_000
"""A 3-point truck6 study or one analysis, plus numba compiling on a cold cache."""


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Server]:
    directory = tmp_path_factory.mktemp("dashboard")
    server = Server(f"sqlite:///{directory / 'raildyn.db'}", directory / "serve.log", workers=1,
                    env={"RAILDYN_API_TOKEN": TOKEN})
    headers = {"Authorization": f"Bearer {TOKEN}"}
    try:
        wait_until(lambda: server.client.get("/ready", headers=headers).status_code == 200, 60,
                   "a worker")
        yield server
    finally:
        server.stop()


@pytest.fixture(scope="module")
def page(chromium, server: Server):
    """A tab whose every request to another host is refused and recorded, as is every
    uncaught script error."""
    page = chromium.new_page()
    page.outside = []  # type: ignore[attr-defined]  # a list this test hangs on its page
    script_errors: list[str] = []
    page.on("pageerror", lambda error: script_errors.append(str(error)))

    def local_only(route) -> None:
        url = route.request.url
        if url.startswith((server.url, "blob:", "data:")):
            route.continue_()
        else:
            page.outside.append(url)  # type: ignore[attr-defined]  # a list this test hangs on its page
            route.abort()

    page.route("**/*", local_only)
    page.goto(f"{server.url}/ui")
    page.fill("#token-input", TOKEN)
    page.click("#token-form button")
    page.wait_for_selector("#studies tbody tr")
    yield page
    assert page.outside == [], "the dashboard reached outside the server"  # type: ignore[attr-defined]  # a list this test hangs on its page
    assert script_errors == []
    page.close()


def _loaded(page, selector: str) -> None:
    """Wait until the image at ``selector`` is decoded (a plot, not a broken icon)."""
    page.wait_for_function(
        "s => { const i = document.querySelector(s); "
        "return i && i.complete && i.naturalWidth > 0; }",
        arg=selector, timeout=RUN_TIMEOUT_MS)


def test_study_from_the_form_to_its_plot_and_csv(page, figures: Path) -> None:
    page.check("input[name=run][value=study]")
    page.select_option("select[name=preset]", "mit-conventional-new")
    page.fill("input[name=axis1_field]", "primary.longitudinal_stiffness")
    page.fill("input[name=axis1_start]", "1.0e5 lbf/ft")
    page.fill("input[name=axis1_stop]", "2.0e5 lbf/ft")
    page.fill("input[name=axis1_num]", "3")
    page.click("#submit")
    page.wait_for_url(re.compile(r"/ui/studies/st_[0-9a-f]+$"))
    page.wait_for_selector("#status .status-succeeded", timeout=RUN_TIMEOUT_MS)
    assert page.text_content("#progress-text").startswith("3 of 3 points done")
    _loaded(page, "figure[data-plot=critical-speed] img")
    assert page.locator("#results tbody tr").count() == 3
    page.screenshot(path=figures / "dashboard-study.png", full_page=True)

    with page.expect_download() as download_info:
        page.click("#csv")
    table = list(csv.reader(io.StringIO(Path(download_info.value.path()).read_text())))
    assert table[0][:3] == ["index", "primary.longitudinal_stiffness [N/m]", "critical_speed [m/s]"]
    assert [row[0] for row in table[1:]] == ["0", "1", "2"]
    speeds = [float(row[2]) for row in table[1:]]
    assert all(10 < v < 134.2 for v in speeds), speeds


def test_analysis_from_the_form_shows_its_headline_and_plots(page, figures: Path) -> None:
    page.click("a.brand")
    page.check("input[name=run][value=stability]")
    page.select_option("select[name=preset]", "mit-conventional-new")
    page.click("#submit")
    page.wait_for_url(re.compile(r"/ui/analyses/an_[0-9a-f]+$"))
    page.wait_for_selector("#status .status-succeeded", timeout=RUN_TIMEOUT_MS)
    _loaded(page, "figure[data-plot=damping] img")
    critical = page.locator(".number", has_text="Critical speed").locator(".value").text_content()
    assert re.fullmatch(r"[\d.]+ m/s \([\d.]+ km/h\)", critical), critical
    page.screenshot(path=figures / "dashboard-analysis.png", full_page=True)

    page.click("a.brand")
    page.wait_for_selector("#analyses tbody tr[data-id^=an_]")
    page.wait_for_selector("#studies tbody tr[data-id^=st_]")
    page.check("input[name=run][value=study]")  # the form as a study shows it
    page.fill("input[name=axis1_field]", "wheel_rail.conicity")
    page.fill("input[name=axis1_start]", "0.05")
    page.fill("input[name=axis1_stop]", "0.4")
    page.screenshot(path=figures / "dashboard-runs.png", full_page=True)


def test_curving_analysis_shows_work_l_over_v_and_angle_of_attack(page, figures: Path) -> None:
    page.click("a.brand")
    page.check("input[name=run][value=curving]")
    page.select_option("select[name=preset]", "mit-conventional-new")
    page.fill("input[name=degree_of_curve]", "10")
    page.click("#submit")
    page.wait_for_url(re.compile(r"/ui/analyses/an_[0-9a-f]+$"))
    page.wait_for_selector("#status .status-succeeded", timeout=RUN_TIMEOUT_MS)
    _loaded(page, "figure[data-plot=work] img")
    numbers = dict(zip(page.locator(".number .label").all_text_contents(),
                       page.locator(".number .value").all_text_contents(), strict=True))
    assert numbers["Flanging-wheel work"].endswith("N (J/m)")
    assert float(numbers["Flanging-wheel L/V"]) > 0
    assert numbers["Lead angle of attack"].endswith("mrad")
    page.select_option("#units", "imperial")
    page.locator(".number .value", has_text="ft·lbf/ft").first.wait_for()
    _loaded(page, "figure[data-plot=work][data-source$='units=imperial'] img")
    page.screenshot(path=figures / "dashboard-curving.png", full_page=True)
    page.select_option("#units", "si")


def test_user_input_is_shown_as_text_never_as_markup(page) -> None:
    page.goto(page.url.split("/ui")[0] + "/ui")
    page.wait_for_selector("#studies tbody tr")
    evil = '<img src=x onerror="window.__xss=1">'
    page.check("input[name=run][value=stability]")
    page.fill("textarea[name=overrides]", f"primary.longitudinal_stiffness = {evil}")
    page.click("#submit")
    page.wait_for_selector("#form-errors:not([hidden])")
    assert evil in page.text_content("#form-errors")
    assert page.locator("#form-errors img").count() == 0
    assert page.evaluate("window.__xss") is None


def test_api_docs_load_without_the_internet(page) -> None:
    base = page.url.split("/ui")[0]
    page.goto(f"{base}/docs")
    page.locator(".swagger-ui .info .title", has_text="raildyn").wait_for()
    assert page.locator(".swagger-ui .opblock").count() > 10
    page.goto(f"{base}/redoc")
    page.get_by_role("heading", name=re.compile(r"^raildyn")).first.wait_for()
