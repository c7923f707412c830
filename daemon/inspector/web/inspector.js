// The indigologd inspector page (docs/inspector.md). Plain JS, no build step:
// it reads /api/history once, follows /api/stream (Server-Sent Events) for
// every new trace record, and /api/state for the status, the program, the
// fluents and the devices. Nothing here polls the cycle: the daemon answers
// from what the cycle published after its last step.
(function () {
  "use strict";
  const $ = (id) => document.getElementById(id);
  const records = [];          // every trace record seen, in seq order
  let lastSeq = 0;
  let selectedSeq = null;      // the timeline row picked (null: follow the present)
  let state = null;
  let stateTimer = null;
  let shownProgram = null;

  // What a record is, for the filters and colours.
  function category(r) {
    if (r.kind === "action") return r.outcome !== undefined && r.outcome !== "failed" ? "sensing" : "action";
    if (r.kind === "exog" || r.kind === "system" || r.kind === "device") return r.kind;
    return "other";
  }

  function describe(r) {
    switch (r.kind) {
      case "action": return r.outcome !== undefined ? `${r.term} → ${r.outcome}` : r.term;
      case "exog": return r.term;
      case "device": return `${r.term} ${r.event}`;
      case "end": return `${r.status}${r.reason ? ": " + r.reason : ""}`;
      case "start": return `start ${(r.files || []).map((f) => f.split("/").pop()).join(" ")}`;
      case "interrupt": return `${r.term} (${r.latency_us} µs)`;
      default: return r.term || "";
    }
  }

  function extra(r) {
    if (r.kind === "action") return `[${r.device}] #${r.n}`;
    if (r.kind === "exog") return `from ${r.source}`;
    if (r.kind === "pause" || r.kind === "resume") return `history ${r.history_length}`;
    return "";
  }

  function rowFor(r, fresh) {
    const li = document.createElement("li");
    const cat = category(r);
    li.className = `rec k-${cat}` + (fresh ? " fresh" : "");
    li.dataset.kind = cat;
    li.dataset.seq = r.seq;
    const cells = [
      ["seq", String(r.seq)],
      ["time", (r.time || "").slice(11, 23)],
      ["kind", cat === "sensing" ? "sensing" : r.kind],
      ["term", describe(r)],
    ];
    for (const [cls, text] of cells) {
      const span = document.createElement("span");
      span.className = cls;
      span.textContent = text;
      li.appendChild(span);
    }
    const more = extra(r);
    if (more) {
      const span = document.createElement("span");
      span.className = "extra";
      span.textContent = " " + more;
      li.lastChild.appendChild(span);
    }
    li.addEventListener("click", () => select(r.seq === selectedSeq ? null : r.seq));
    li.addEventListener("animationend", () => li.classList.remove("fresh"));
    applyFilter(li, r);
    return li;
  }

  function activeKinds() {
    return new Set([...document.querySelectorAll("#filters input[type=checkbox]:checked")].map((c) => c.value));
  }

  function applyFilter(li, r) {
    const kinds = activeKinds();
    const text = $("filter-text").value.trim().toLowerCase();
    const shown = kinds.has(li.dataset.kind) && (!text || li.textContent.toLowerCase().includes(text));
    li.hidden = !shown;
  }

  function refilter() {
    const bySeq = new Map(records.map((r) => [String(r.seq), r]));
    for (const li of $("timeline").children) applyFilter(li, bySeq.get(li.dataset.seq));
  }

  function add(r, fresh) {
    if (r.seq <= lastSeq) return;
    lastSeq = r.seq;
    records.push(r);
    if (records.length > 5000) {  // the page keeps what the daemon keeps, at most
      records.shift();
      $("timeline").firstChild && $("timeline").removeChild($("timeline").firstChild);
    }
    const list = $("timeline");
    const atBottom = list.scrollTop + list.clientHeight >= list.scrollHeight - 30;
    list.appendChild(rowFor(r, fresh));
    if (atBottom) list.scrollTop = list.scrollHeight;
  }

  async function loadHistory() {
    let from = 1;
    for (;;) {
      const reply = await fetch(`/api/history?from=${from}&limit=5000`);
      if (!reply.ok) break;
      const page = await reply.json();
      if (page.truncated && from === 1)
        $("stream-note").textContent = `records before ${page.first_kept} are no longer kept by the daemon`;
      for (const r of page.records) add(r, false);
      if (!page.more || page.records.length === 0) break;
      from = page.records[page.records.length - 1].seq + 1;
    }
  }

  function follow() {
    const source = new EventSource(`/api/stream?from=${lastSeq + 1}`);
    source.onmessage = (e) => {
      add(JSON.parse(e.data), true);
      scheduleState();
    };
    source.addEventListener("gap", (e) => {
      const gap = JSON.parse(e.data);
      $("stream-note").textContent = `records ${gap.from}–${gap.to} were missed (the daemon keeps the latest only)`;
    });
    source.onerror = () => {
      $("stream-note").textContent = "stream interrupted: reconnecting…";
      if (state && ["final", "failed", "halted", "error"].includes(state.status)) source.close();
    };
    source.onopen = () => { $("stream-note").textContent = ""; };
    // A reconnect asks from the last id the browser saw (Last-Event-ID);
    // the daemon resumes there.
  }

  function scheduleState() {
    if (stateTimer) return;
    stateTimer = setTimeout(() => { stateTimer = null; refreshState(); }, 80);
  }

  async function refreshState() {
    let reply;
    try {
      reply = await fetch("/api/state");
    } catch (e) {
      setStatus("gone");
      return;
    }
    if (!reply.ok) return;
    state = await reply.json();
    setStatus(state.status);
    $("history-length").textContent = state.history_length;
    const step = state.step || {};
    $("think").textContent = step.computing ? `${fmtMs(step.elapsed_ms)} (thinking)` : fmtMs(step.last_elapsed_ms);
    if (state.program !== shownProgram) {
      shownProgram = state.program;
      $("program").textContent = prettyProgram(state.program);
      $("program").title = state.program;
    }
    renderDevices(state.devices || []);
    if (selectedSeq === null) renderPresentFluents();
  }

  // The program's term text laid out by nesting: a subterm that fits on a
  // line stays on one, a longer one has its arguments one per line. Quoted
  // atoms and strings are kept whole.
  function parseTerm(s) {
    let i = 0;
    function part() {  // a run of text and bracketed groups, up to , | or a closer
      const parts = [];
      let text = "";
      while (i < s.length) {
        const c = s[i];
        if (c === "'" || c === '"' || c === "`") {
          let j = i + 1;
          while (j < s.length && s[j] !== c) j += s[j] === "\\" ? 2 : 1;
          text += s.slice(i, j + 1);
          i = j + 1;
        } else if (c === "(" || c === "[" || c === "{") {
          if (text) parts.push(text);
          text = "";
          const close = { "(": ")", "[": "]", "{": "}" }[c];
          i++;
          const kids = [];
          const seps = [];
          while (i < s.length) {
            kids.push(part());
            if (s[i] === "," || s[i] === "|") { seps.push(s[i]); i++; continue; }
            if (s[i] === close) i++;
            break;
          }
          parts.push({ open: c, close, kids, seps });
        } else if (c === "," || c === "|" || c === ")" || c === "]" || c === "}") {
          break;
        } else {
          text += c;
          i++;
        }
      }
      if (text) parts.push(text);
      return parts;
    }
    const all = [];
    while (i < s.length) {  // stray closers: keep them as text
      all.push(...part());
      if (i < s.length) all.push(s[i++]);
    }
    return all;
  }

  function flat(parts) {
    return parts.map((p) => typeof p === "string" ? p
      : p.open + p.kids.map((k, n) => flat(k) + (n < p.seps.length ? p.seps[n] : "")).join("") + p.close).join("");
  }

  function layout(parts, indent, width) {
    if (indent.length + flat(parts).length <= width) return flat(parts);
    return parts.map((p) => {
      if (typeof p === "string") return p;
      const inner = indent + "  ";
      const kids = p.kids.map((k, n) => inner + layout(k, inner, width) + (n < p.seps.length ? p.seps[n] : ""));
      return p.open + "\n" + kids.join("\n") + "\n" + indent + p.close;
    }).join("");
  }

  function prettyProgram(text) {
    if (!text || text.length > 20000) return text || "";
    try {
      return layout(parseTerm(text), "", 64);
    } catch (e) {
      return text;
    }
  }

  function fmtMs(ms) {
    if (ms === undefined || ms === null) return "–";
    return ms >= 1000 ? `${(ms / 1000).toFixed(2)} s` : `${ms.toFixed(ms < 10 ? 2 : 0)} ms`;
  }

  function setStatus(status) {
    const badge = $("status");
    badge.textContent = status;
    badge.className = `badge ${status}`;
  }

  function renderDevices(devices) {
    const ul = $("devices");
    ul.textContent = "";
    for (const d of devices) {
      const li = document.createElement("li");
      const name = document.createElement("span");
      name.textContent = d.name;
      const st = document.createElement("span");
      st.textContent = d.status;
      st.className = `st-${d.status}`;
      li.append(name, st);
      ul.appendChild(li);
    }
  }

  // Fluents: the values at a step, with what changed since the step before
  // highlighted. Steps are the history lengths the daemon kept a snapshot of.
  let fluentSteps = [];
  async function steps() {
    const reply = await fetch("/api/fluents");
    if (!reply.ok) return [];
    const body = await reply.json();
    fluentSteps = body.steps || [];
    return fluentSteps;
  }

  async function fluentsAt(at) {
    if (at === undefined || at === null) return null;
    const reply = await fetch(`/api/fluents?at=${at}`);
    if (!reply.ok) return null;
    return (await reply.json()).fluents;
  }

  async function renderPresentFluents() {
    if (!state) return;
    const list = await steps();
    const index = list.findIndex((s) => s.at === state.fluents_at);
    const before = index > 0 ? await fluentsAt(list[index - 1].at) : null;
    if (selectedSeq !== null) return;  // picked meanwhile
    renderFluents(state.fluents, before, `now, after ${state.fluents_at} history entries`);
  }

  async function select(seq) {
    selectedSeq = seq;
    for (const li of $("timeline").children) li.classList.toggle("selected", seq !== null && li.dataset.seq == seq);
    if (seq === null) {
      renderPresentFluents();
      return;
    }
    const list = await steps();
    // The snapshot published after the record: the first one at or after its seq.
    const index = list.findIndex((s) => s.seq >= seq);
    if (index < 0) {
      renderFluents(state ? state.fluents : {}, null, `record ${seq}: no later snapshot yet (showing now)`);
      return;
    }
    const now = await fluentsAt(list[index].at);
    const before = index > 0 ? await fluentsAt(list[index - 1].at) : null;
    if (selectedSeq !== seq) return;
    if (now === null) {
      renderFluents({}, null, `record ${seq}: no longer kept`);
      return;
    }
    renderFluents(now, before, `after record ${seq} (${list[index].at} history entries)`);
  }

  function renderFluents(now, before, caption) {
    $("fluents-caption").textContent = caption;
    const body = $("fluents").tBodies[0];
    body.textContent = "";
    for (const name of Object.keys(now || {})) {
      const tr = document.createElement("tr");
      const was = before ? before[name] : undefined;
      const changed = before !== null && was !== now[name];
      if (changed) tr.className = "changed";
      for (const [text, cls] of [[name, ""], [now[name], "value"], [changed ? (was === undefined ? "—" : was) : "", "before"]]) {
        const td = document.createElement("td");
        td.textContent = text;
        if (cls) td.className = cls;
        tr.appendChild(td);
      }
      body.appendChild(tr);
    }
  }

  async function post(path, body) {
    const reply = await fetch(path, { method: "POST", body, headers: { "Content-Type": "text/plain" } });
    return (await reply.text()).trim();
  }

  function showReply(element, text) {
    element.textContent = text;
    element.className = "reply " + (text.startsWith("ok") ? "ok" : "err");
  }

  for (const button of document.querySelectorAll(".controls button")) {
    button.addEventListener("click", async () => {
      showReply($("reply"), await post("/api/control", button.dataset.command));
      refreshState();
    });
  }

  $("exog-form").addEventListener("submit", async (e) => {
    e.preventDefault();
    const text = $("exog-input").value;
    showReply($("exog-reply"), await post("/api/exog", text));
    refreshState();
  });

  $("filters").addEventListener("input", refilter);

  (async function startUp() {
    await refreshState();
    await loadHistory();
    follow();
    // Status and think time move without records too (a long step).
    setInterval(refreshState, 1000);
  })();
})();
