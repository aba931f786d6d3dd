#include "report/gallery_assets.hpp"

namespace micro3d::report {

// The side colours arrive as --player and --opponent (set by the page from
// render.yaml); --player-ink and --opponent-ink are darker versions for text
// on white, which the light video colours are too pale for.
const char* const kGalleryCss = R"css(
*, *::before, *::after { box-sizing: border-box; }
html { -webkit-text-size-adjust: 100%; }
body {
  margin: 0; color: #1c1e21; background: #f6f7f9;
  font: 15px/1.5 system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", "Noto Sans",
        "Liberation Sans", Arial, sans-serif;
}
code, pre, .mono { font-family: ui-monospace, "SFMono-Regular", Menlo, Consolas, "DejaVu Sans Mono",
                   "Liberation Mono", monospace; font-size: 0.86em; }
header.top { background: #fff; border-bottom: 1px solid #dde1e6; padding: 18px 32px 14px; }
header.top h1 { margin: 0; font-size: 1.45rem; font-weight: 650; letter-spacing: -0.01em; }
header.top p { margin: 4px 0 0; color: #57606a; }
.legend-sides { display: flex; gap: 18px; margin-top: 8px; color: #30363d; font-size: 0.92rem; }
.legend-sides span::before { content: ""; display: inline-block; width: 11px; height: 11px;
  border-radius: 50%; margin-right: 6px; vertical-align: -1px; }
.legend-sides .side-0::before { background: var(--player); }
.legend-sides .side-1::before { background: var(--opponent); }
main { max-width: 1480px; margin: 0 auto; padding: 20px 32px 40px; }
h2 { font-size: 1.15rem; font-weight: 650; margin: 28px 0 10px; }
.notes { margin: 0 0 12px; padding: 10px 14px; background: #fff8e1; border: 1px solid #f0d58c;
  border-radius: 6px; }
.explorer { display: grid; grid-template-columns: minmax(0, 1fr) minmax(380px, 0.95fr); gap: 24px;
  align-items: start; }
.card { background: #fff; border: 1px solid #dde1e6; border-radius: 8px; padding: 14px 16px; }
figure { margin: 0 0 20px; }
figure.front figcaption { font-weight: 600; margin-bottom: 6px; }
svg.plot { display: block; width: 100%; height: auto; font-size: 12px; fill: #30363d; }
svg.plot .grid { stroke: #e8eaed; stroke-width: 1; fill: none; }
svg.plot .frame { stroke: #1c1e21; stroke-width: 1; fill: none; }
svg.plot .axis-label { font-size: 14px; fill: #1c1e21; }
svg.plot .member { cursor: pointer; }
svg.plot .member .dot { stroke: #1c1e21; stroke-width: 1.3; }
svg.plot .member text { font-size: 11px; font-weight: 700; fill: #0d1117; pointer-events: none; }
svg.plot .member .ring { fill: none; stroke: transparent; stroke-width: 2.5; }
svg.plot .leaders { pointer-events: none; }
svg.plot .leader { stroke: #1c1e21; stroke-width: 1; fill: none; }
svg.plot .spot { fill: #1c1e21; }
svg.plot .member:hover .dot { stroke-width: 2.2; }
svg.plot .member.selected .ring { stroke: #1c1e21; }
svg.plot .member:focus { outline: none; }
svg.plot .member:focus-visible .ring { stroke: #0b57d0; stroke-width: 3.5; stroke-dasharray: 4 2; }
.legend { display: flex; flex-wrap: wrap; gap: 4px 16px; margin: 4px 0 8px; font-size: 0.9rem;
  color: #30363d; }
.legend .swatch { vertical-align: -2px; margin-right: 4px; }
ol.member-list { list-style: none; margin: 6px 0 0; padding: 0; display: grid;
  grid-template-columns: repeat(auto-fill, minmax(250px, 1fr)); gap: 4px 12px; }
ol.member-list a { display: flex; gap: 8px; align-items: baseline; padding: 3px 6px;
  border-radius: 5px; color: inherit; text-decoration: none; }
ol.member-list a:hover { background: #f0f3f6; }
ol.member-list a.selected { background: #e7effb; }
a:focus-visible, button:focus-visible, summary:focus-visible {
  outline: 3px solid #0b57d0; outline-offset: 2px; border-radius: 4px; }
.num { display: inline-block; min-width: 1.6em; text-align: center; font-weight: 700;
  font-size: 0.8rem; border-radius: 999px; border: 1px solid #1c1e21; color: #0d1117; }
.num.side-0 { background: var(--player); }
.num.side-1 { background: var(--opponent); }
.objectives { color: #57606a; font-variant-numeric: tabular-nums; }
.small { color: #57606a; font-size: 0.84em; }
.panel { position: sticky; top: 12px; }
.panel video { display: block; width: 100%; aspect-ratio: 16 / 9; background: #0d1117;
  border-radius: 6px; }
.caption { margin: 6px 0 4px; color: #57606a; font-size: 0.9rem; }
.choices { display: flex; flex-wrap: wrap; gap: 6px; margin: 4px 0 8px; }
.choices button { font: inherit; font-size: 0.85rem; padding: 3px 10px; border-radius: 999px;
  border: 1px solid #c4cad1; background: #fff; cursor: pointer; }
.choices button[aria-pressed="true"] { background: #1c1e21; color: #fff; border-color: #1c1e21; }
.member-details { border-top: 1px solid #e3e6ea; padding-top: 10px; margin-top: 10px; }
body.scripted .member-details { border-top: 0; margin-top: 4px; }
.member-details h3 { margin: 0 0 6px; font-size: 1.05rem; font-weight: 650; }
.pill { display: inline-block; font-size: 0.78rem; font-weight: 600; padding: 1px 9px;
  border-radius: 999px; margin-right: 8px; vertical-align: 2px; color: #0d1117; }
.pill.side-0 { background: var(--player); }
.pill.side-1 { background: var(--opponent); }
dl.facts { display: grid; grid-template-columns: max-content 1fr; gap: 2px 14px; margin: 6px 0 10px; }
dl.facts dt { color: #57606a; }
dl.facts dd { margin: 0; font-variant-numeric: tabular-nums; overflow-wrap: anywhere; }
table { border-collapse: collapse; width: 100%; font-size: 0.88rem; font-variant-numeric: tabular-nums; }
caption { text-align: left; color: #57606a; padding-bottom: 4px; caption-side: top; }
th, td { text-align: left; padding: 4px 8px; border-bottom: 1px solid #e3e6ea; vertical-align: top; }
th { font-weight: 600; background: #f6f7f9; }
td.n, th.n { text-align: right; white-space: nowrap; }
span.b-0 { color: var(--player-ink); font-weight: 600; }
span.b-1 { color: var(--opponent-ink); font-weight: 600; }
details { margin: 10px 0; }
summary { cursor: pointer; font-weight: 600; }
code.chromosome { display: block; margin-top: 6px; padding: 8px 10px; background: #f6f7f9;
  border-radius: 5px; overflow-wrap: anywhere; word-break: break-all; line-height: 1.35; }
.commands p { margin: 8px 0 2px; color: #30363d; font-size: 0.9rem; }
pre { margin: 0; padding: 8px 10px; background: #0d1117; color: #e6edf3; border-radius: 5px;
  overflow-x: auto; white-space: pre-wrap; overflow-wrap: anywhere; }
.videos-list { font-size: 0.88rem; }
.paths { margin: 0.6rem 0; }
.paths img { display: block; width: 100%; height: auto; background: #fff; border: 1px solid #d0d7de; }
.paths figcaption { font-size: 0.8rem; color: #57606a; }
.overview { display: grid; grid-template-columns: repeat(auto-fill, minmax(420px, 1fr)); gap: 18px; }
.overview video { display: block; width: 100%; aspect-ratio: 16 / 9; background: #0d1117;
  border-radius: 6px; }
.overview figcaption { margin-top: 6px; color: #30363d; font-size: 0.92rem; }
.table-wrap { overflow-x: auto; margin-bottom: 18px; }
footer { color: #57606a; font-size: 0.85rem; margin-top: 28px; }
a { color: #0b57d0; }
@media (max-width: 980px) { .explorer { grid-template-columns: 1fr; } .panel { position: static; } }
)css";

// Choosing a member: its details shown, the others hidden, its first video
// playing in the one <video>, and buttons for its other videos. The hash
// names the member (#m3), so a link to one opens it. Every promise and
// history call is guarded: the page must log no error from file://.
const char* const kGalleryScript = R"js(
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('gallery-data').textContent);
  var player = document.getElementById('player');
  var caption = document.getElementById('player-caption');
  var choices = document.getElementById('video-choices');
  function each(selector, f) { Array.prototype.forEach.call(document.querySelectorAll(selector), f); }
  function play(video) {
    if (!video) {
      player.removeAttribute('src');
      player.load();
      player.hidden = true;
      caption.textContent = 'No video of this member was rendered.';
      return;
    }
    player.hidden = false;
    if (player.getAttribute('src') !== video.src) {
      player.setAttribute('src', video.src);
      var started = player.play();
      if (started && started.catch) started.catch(function () {});
    }
    caption.textContent = video.caption;
    Array.prototype.forEach.call(choices.querySelectorAll('button'), function (b) {
      b.setAttribute('aria-pressed', b.getAttribute('data-src') === video.src ? 'true' : 'false');
    });
  }
  function select(key) {
    var m = Object.prototype.hasOwnProperty.call(data.members, key) ? data.members[key] : null;
    if (!m) return false;
    each('.member-details', function (s) { s.hidden = s.getAttribute('data-member') !== key; });
    each('a[data-member]', function (a) {
      var on = a.getAttribute('data-member') === key;
      a.classList.toggle('selected', on);
      if (on) a.setAttribute('aria-current', 'true'); else a.removeAttribute('aria-current');
    });
    choices.textContent = '';
    if (m.videos.length > 1) {
      m.videos.forEach(function (v) {
        var b = document.createElement('button');
        b.type = 'button';
        b.textContent = v.caption;
        b.setAttribute('data-src', v.src);
        b.addEventListener('click', function () { play(v); });
        choices.appendChild(b);
      });
    }
    play(m.videos[0]);
    return true;
  }
  document.addEventListener('click', function (e) {
    var a = e.target && e.target.closest ? e.target.closest('a[data-member]') : null;
    if (!a) return;
    e.preventDefault();
    var key = a.getAttribute('data-member');
    try { history.replaceState(null, '', '#' + key); } catch (err) { /* file:// may refuse */ }
    select(key);
  });
  window.addEventListener('hashchange', function () { select(location.hash.slice(1)); });
  document.body.classList.add('scripted');
  if (!select(location.hash.slice(1))) select(data.first);
})();
)js";

}  // namespace micro3d::report
