"""course.widgets.predict in a real front end: nothing is revealed before the guess.

Voilà renders ``pages/predict-ask.ipynb`` (it forces the "ask" mode, since the server
inherits pytest's environment); Chromium picks a wrong option, commits, and then sees the
figure and the verdict.
"""

from tests.browser.test_explorers_browser import (  # noqa: F401  (open_notebook is a fixture)
    RENDER_TIMEOUT_MS,
    open_notebook,
    wait_until,
)


def _pictures(box):
    return box.locator(".widget-output img").count()


def test_guess_first_then_figure_and_verdict(open_notebook):  # noqa: F811
    page, console = open_notebook("pages/predict-ask.ipynb")
    box = page.locator(".widget-vbox").filter(has=page.get_by_text("Predict:")).first
    box.wait_for(state="visible", timeout=RENDER_TIMEOUT_MS)
    commit = box.get_by_role("button", name="Commit")
    assert commit.is_disabled(), "Commit must wait for a chosen option"
    assert _pictures(box) == 0, "the figure is shown before the guess"

    box.get_by_text("no", exact=True).click()
    wait_until(page, commit.is_enabled, what="Commit enabled after choosing")
    commit.click()

    wait_until(page, lambda: _pictures(box) == 1, what="the revealed figure")
    verdict = box.locator(".widget-html").filter(has_text="You predicted")
    wait_until(page, lambda: verdict.count() == 1, what="the verdict line")
    assert "✘ You predicted no; it is yes. Two points make a line." in verdict.text_content()
    assert commit.is_disabled(), "a guess is committed once"
    console.check()
