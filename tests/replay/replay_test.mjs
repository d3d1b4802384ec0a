// Opens a gridnav replay page in headless Chromium, plays it, and checks that the robot moves,
// the map redraws, the v and omega plots are drawn with a cursor that follows the time, and the
// controls work (slider, pause, layers). Usage: node replay_test.mjs PAGE.html [SCREENSHOT.png]
import { chromium } from "playwright-core";
import { pathToFileURL } from "node:url";
import { existsSync } from "node:fs";

const page_path = process.argv[2];
const screenshot = process.argv[3];
if (!page_path || !existsSync(page_path)) {
  console.error(`usage: node replay_test.mjs PAGE.html [SCREENSHOT.png] (no page at '${page_path}')`);
  process.exit(2);
}
const executablePath = process.env.CHROMIUM || "/usr/bin/chromium";

let failures = 0;
let checks = 0;
function check(ok, what) {
  ++checks;
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) ++failures;
}

const browser = await chromium.launch({ executablePath, args: ["--no-sandbox"] });
try {
  const page = await browser.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  // No network at view time: any request beyond the file itself fails the test.
  const requests = [];
  page.on("request", (r) => { if (!r.url().startsWith("file:")) requests.push(r.url()); });
  await page.goto(pathToFileURL(page_path).href);
  await page.waitForFunction(() => window.gridnavReplay !== undefined);

  // Counts pixels of a canvas near a colour (r, g, b within tol), in the page.
  const count = (id, rgb, tol = 40) => page.evaluate(([id, rgb, tol]) => {
    const c = document.getElementById(id);
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i] - rgb[0]) <= tol && Math.abs(d[i + 1] - rgb[1]) <= tol && Math.abs(d[i + 2] - rgb[2]) <= tol) ++n;
    }
    return n;
  }, [id, rgb, tol]);
  // A digest of a canvas's pixels, to tell whether it changed.
  const digest = (id) => page.evaluate((id) => {
    const c = document.getElementById(id);
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let h = 0;
    for (let i = 0; i < d.length; i += 7) h = (h * 31 + d[i]) >>> 0;
    return h;
  }, id);
  // The x of the plot's cursor: the column with the most cursor-red pixels.
  const cursorX = (id) => page.evaluate((id) => {
    const c = document.getElementById(id);
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let best = -1, bestN = 0;
    for (let x = 0; x < c.width; ++x) {
      let n = 0;
      for (let y = 0; y < c.height; ++y) {
        const i = 4 * (y * c.width + x);
        if (d[i] > 200 && d[i + 1] < 60 && d[i + 2] < 60) ++n;
      }
      if (n > bestN) { bestN = n; best = x; }
    }
    return best;
  }, id);

  const steps = await page.evaluate(() => window.gridnavReplay.steps);
  check(steps > 10, `the page holds the trace (${steps} steps)`);
  const start = await page.evaluate(() => window.gridnavReplay.robot());
  const blue = await count("plot-v", [26, 64, 230]);
  const purple = await count("plot-omega", [140, 26, 166]);
  check(blue > 200, `the v plot draws its curve (${blue} blue pixels)`);
  check(purple > 200, `the omega plot draws its curve (${purple} purple pixels)`);
  const cursor0 = await cursorX("plot-v");
  const map0 = await digest("map");

  // Play at 20x for 1.5 s.
  await page.selectOption("#speed", "20");
  await page.click("#play");
  check((await page.textContent("#play")) === "Pause", "the play button turns into pause");
  await page.waitForTimeout(1500);
  await page.click("#play");
  const played = await page.evaluate(() => ({ i: window.gridnavReplay.index, playing: window.gridnavReplay.playing, p: window.gridnavReplay.robot() }));
  check(!played.playing, "pause stops the replay");
  check(played.i > 50, `the replay advanced (step ${played.i})`);
  const moved = Math.hypot(played.p.x - start.x, played.p.y - start.y);
  check(moved > 0.5, `the robot moved ${moved.toFixed(2)} m`);
  check((await digest("map")) !== map0, "the map was redrawn");
  const cursor1 = await cursorX("plot-v");
  check(cursor1 > cursor0, `the plot's cursor followed the time (x ${cursor0} -> ${cursor1})`);
  check(Number(await page.inputValue("#time")) === played.i, "the slider follows the replay");
  const held = await page.evaluate(() => window.gridnavReplay.index);
  await page.waitForTimeout(300);
  check((await page.evaluate(() => window.gridnavReplay.index)) === held, "paused, it stays where it is");

  // The slider seeks.
  const last = steps - 1;
  await page.fill("#time", String(last));
  await page.dispatchEvent("#time", "input");
  const end = await page.evaluate(() => ({ i: window.gridnavReplay.index, p: window.gridnavReplay.robot() }));
  check(end.i === last, "the slider seeks to the end");
  check(Math.hypot(end.p.x - played.p.x, end.p.y - played.p.y) > 0.5, "seeking moves the robot");
  check((await cursorX("plot-v")) > cursor1, "the cursor moves with the slider");

  // Layers: turning the rollouts and the B-spline off changes the map.
  await page.fill("#time", String(Math.floor(last / 2)));
  await page.dispatchEvent("#time", "input");
  const withLayers = await digest("map");
  const orange = await count("map", [224, 128, 0], 60);
  await page.uncheck("#layer-rollouts");
  const orangeOff = await count("map", [224, 128, 0], 60);
  check(orangeOff < orange, `the rollouts layer turns off (${orange} -> ${orangeOff} orange pixels)`);
  await page.uncheck("#layer-bspline");
  check((await digest("map")) !== withLayers, "the B-spline layer turns off");
  await page.check("#layer-rollouts");
  await page.check("#layer-bspline");
  check((await digest("map")) === withLayers, "and both come back");
  // The movers as the robot tracks them: seek to a step with tracks; their layer draws blue.
  const tracked = await page.evaluate(() => {
    const T = JSON.parse(document.getElementById("trace").textContent);
    return T.trace.findIndex((s) => s.tracked && s.tracked.length > 0);
  });
  check(tracked >= 0, `the trace holds the navigator's tracks (first at step ${tracked})`);
  await page.fill("#time", String(tracked));
  await page.dispatchEvent("#time", "input");
  const blueOn = await count("map", [10, 143, 214], 40);
  await page.uncheck("#layer-tracked");
  const blueOff = await count("map", [10, 143, 214], 40);
  check(blueOff < blueOn, `the tracked movers' layer turns off (${blueOn} -> ${blueOff} pixels)`);
  await page.check("#layer-tracked");
  const alone = await page.evaluate(() => (JSON.parse(document.getElementById("trace").textContent).without_movers || []).length);
  check(alone > 10, `the plots have the run without movers beside (${alone} steps)`);
  const grey = await count("plot-v", [136, 136, 136], 20);
  check(grey > 50, `the v plot draws it dashed (${grey} grey pixels)`);

  // The yaw reads in (-180, 180] degrees, at every step.
  const yaws = await page.evaluate(() => {
    const R = window.gridnavReplay, T = JSON.parse(document.getElementById("trace").textContent);
    const all = T.trace.map((s) => R.yawDegrees(s.yaw));
    return { ok: all.every((d) => d > -180 && d <= 180), turn: R.yawDegrees(1.5 * Math.PI), half: R.yawDegrees(-Math.PI) };
  });
  check(yaws.ok && Math.abs(yaws.turn + 90) < 1e-9 && Math.abs(yaws.half - 180) < 1e-9,
        `the yaw reads in (-180, 180] (3 pi / 2 -> ${yaws.turn}, -pi -> ${yaws.half})`);
  const shown = Number(((await page.textContent("#status")).match(/m, (-?[0-9]+) deg/) || [])[1]);
  check(shown > -180 && shown <= 180, `the status shows it so (${shown} deg)`);

  // Zoom with the wheel about the pointer, pan by dragging, and "Fit view" back.
  const fitted = await page.evaluate(() => window.gridnavReplay.view());
  check(fitted.area.w > 0 && fitted.area.h > 0 && fitted.scale === fitted.fitScale,
        `the view starts fitted to the occupied area (${fitted.area.w.toFixed(1)} x ${fitted.area.h.toFixed(1)} m)`);
  const box = await page.locator("#map").boundingBox();
  const beforeZoom = await digest("map");
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, -600);
  await page.waitForTimeout(100);
  const zoomed = await page.evaluate(() => window.gridnavReplay.view());
  check(zoomed.scale > 1.5 * fitted.scale, `the wheel zooms in (${fitted.scale.toFixed(1)} -> ${zoomed.scale.toFixed(1)} px/m)`);
  check((await digest("map")) !== beforeZoom, "the zoomed map is redrawn");
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 80, box.y + box.height / 2 + 40, { steps: 4 });
  await page.mouse.up();
  const panned = await page.evaluate(() => window.gridnavReplay.view());
  const dx = (zoomed.x - panned.x) * zoomed.scale, dy = (panned.y - zoomed.y) * zoomed.scale;
  check(Math.abs(dx - 80) < 2 && Math.abs(dy - 40) < 2, `dragging pans the view with the pointer (${dx.toFixed(0)}, ${dy.toFixed(0)} px)`);
  await page.click("#fit");
  const back = await page.evaluate(() => window.gridnavReplay.view());
  check(back.scale === fitted.scale && back.x === fitted.x && back.y === fitted.y, "Fit view restores the fitted view");

  if (screenshot) await page.screenshot({ path: screenshot, fullPage: true });
  check(errors.length === 0, `no script errors${errors.length ? ": " + errors.join("; ") : ""}`);
  check(requests.length === 0, `nothing fetched from the network${requests.length ? ": " + requests.join(", ") : ""}`);
} finally {
  await browser.close();
}
console.log(`${checks - failures} of ${checks} checks passed`);
process.exit(failures === 0 ? 0 : 1);
