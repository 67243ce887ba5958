"""The dashboard's Jinja2 templates and stylesheet, kept in the package (no CDN, nothing fetched)."""

from __future__ import annotations

from jinja2 import DictLoader, Environment, select_autoescape

CSS = """
body{font-family:system-ui,sans-serif;margin:0;color:#222;background:#fafafa}
header{background:#263238;color:#fff;padding:.6em 1.2em;display:flex;gap:1.5em;align-items:center}
header a{color:#cfd8dc;text-decoration:none}header a:hover{color:#fff}
main{padding:1em 1.5em}table{border-collapse:collapse;width:100%;background:#fff}
th,td{border-bottom:1px solid #e0e0e0;padding:.35em .5em;text-align:left;font-size:.9em;vertical-align:top}
th{background:#eceff1}tr.withdrawn td{color:#999;text-decoration:line-through}
form.filters{display:flex;flex-wrap:wrap;gap:.5em;margin-bottom:1em}
input,select,button,textarea{font-size:.9em;padding:.25em .4em}
pre{white-space:pre-wrap;background:#fff;border:1px solid #e0e0e0;padding:.6em;font-size:.85em}
.tag{display:inline-block;padding:0 .4em;border-radius:3px;background:#e3f2fd;font-size:.8em}
.STOP{background:#ffcdd2}.DC{background:#ffe0b2}.AC{background:#c8e6c9}.IDLE{background:#e0e0e0}
.grid{display:grid;grid-template-columns:1fr 1fr;gap:1em}.card{background:#fff;border:1px solid #e0e0e0;padding:.8em}
.muted{color:#777;font-size:.85em}.error{color:#b71c1c}
"""

BASE = """<!doctype html><html><head><meta charset="utf-8"><title>{% block title %}leapad{% endblock %} · leapad</title>
<link rel="stylesheet" href="/admin/static/style.css"></head><body>
<header><strong>leapad-service</strong><a href="/admin/memory">Memory</a><a href="/admin/runs">Runs</a>
<a href="/admin/jobs">Reflection jobs</a><a href="/admin/charts">Charts</a><a href="/admin/logout">Log out</a></header>
<main>{% block body %}{% endblock %}</main></body></html>"""

LOGIN = """{% extends "base.html" %}{% block title %}Log in{% endblock %}{% block body %}
<h2>Log in</h2>{% if error %}<p class="error">{{ error }}</p>{% endif %}
<form method="post" action="/admin/login"><input type="password" name="api_key" placeholder="API key" autofocus>
<button type="submit">Log in</button></form>{% endblock %}"""

MEMORY = """{% extends "base.html" %}{% block title %}Memory bank{% endblock %}{% block body %}
<h2>Memory bank <span class="muted">{{ total }} samples match</span></h2>
<form class="filters" method="get" action="/admin/memory">
<select name="source"><option value="">any source</option>{% for s in sources %}<option {% if f.source == s %}selected{% endif %}>{{ s }}</option>{% endfor %}</select>
<input name="town" placeholder="town" value="{{ f.town or '' }}">
<select name="decision"><option value="">any decision</option>{% for d in decisions %}<option {% if f.decision == d %}selected{% endif %}>{{ d }}</option>{% endfor %}</select>
<select name="withdrawn">{% for w in ["exclude","include","only"] %}<option value="{{ w }}" {% if f.withdrawn == w %}selected{% endif %}>withdrawn: {{ w }}</option>{% endfor %}</select>
<input name="min_ds" size="5" placeholder="DS ≥" value="{{ f.min_ds or '' }}"><input name="max_ds" size="5" placeholder="DS ≤" value="{{ f.max_ds or '' }}">
<input name="since" type="date" value="{{ f.since or '' }}">
<input name="text" placeholder="full-text search" value="{{ f.text or '' }}">
<input name="similar" placeholder="similar to (a scene or caption)" size="30" value="{{ f.similar or '' }}">
<button type="submit" id="apply">Apply</button>
<a href="/admin/memory-export?{{ query }}">Export these (JSONL)</a></form>
<form method="post" action="/admin/memory/bulk" onsubmit="return confirm('Apply to the selected samples?')">
<table id="samples"><tr><th></th><th>id</th>{% if similar %}<th>score</th>{% endif %}<th>source</th><th>town</th><th>decision</th><th>caption</th><th>route DS</th><th>created</th></tr>
{% for row in rows %}{% set s = row.sample %}<tr class="{{ 'withdrawn' if s.withdrawn }}" data-id="{{ s.id }}">
<td><input type="checkbox" name="ids" value="{{ s.id }}"></td><td><a href="/admin/memory/{{ s.id }}">#{{ s.id }}</a></td>
{% if similar %}<td>{{ '%.3f' % row.score }}</td>{% endif %}<td>{{ s.source.value }}</td><td>{{ s.town }}</td>
<td><span class="tag {{ s.decision.value }}">{{ s.decision.value }}</span></td><td>{{ s.caption }}</td>
<td>{{ '%.0f' % s.route_ds if s.route_ds is not none else '' }}</td><td class="muted">{{ s.created_at.strftime('%Y-%m-%d %H:%M') }}</td></tr>{% endfor %}
</table><p><button name="action" value="withdraw" id="bulk-withdraw">Withdraw selected</button>
<button name="action" value="restore" id="bulk-restore">Restore selected</button></p></form>
<p>{% if prev is not none %}<a href="/admin/memory?{{ prev }}">← previous</a>{% endif %}
{% if next %}<a href="/admin/memory?{{ next }}" id="next">next →</a>{% endif %}</p>{% endblock %}"""

SAMPLE = """{% extends "base.html" %}{% block title %}Sample #{{ s.id }}{% endblock %}{% block body %}
<h2>Sample #{{ s.id }} <span class="tag {{ s.decision.value }}">{{ s.decision.value }}</span>
{% if s.withdrawn %}<span class="tag" id="state">withdrawn</span>{% else %}<span class="tag" id="state">active</span>{% endif %}</h2>
<div class="grid"><div class="card"><h3>Scene description D</h3><pre id="scene">{{ s.scene_text }}</pre>
<h3>Compressed caption</h3><pre id="caption">{{ s.caption }}</pre><h3>Reasoning R</h3><pre id="reasoning">{{ s.reasoning }}</pre></div>
<div class="card"><h3>Provenance</h3><table>
<tr><th>source</th><td>{{ s.source.value }}</td></tr><tr><th>town / case</th><td>{{ s.town }} · {{ s.case }}</td></tr>
<tr><th>run / sim time</th><td>{{ s.run_id }} · {{ '%.1f' % s.sim_time }} s</td></tr>
<tr><th>prompt / model</th><td>{{ s.prompt_id or '-' }} · {{ s.model or '-' }}</td></tr>
<tr><th>route DS</th><td>{{ s.route_ds }}</td></tr><tr><th>reflection job</th><td>{% if s.job_id %}<a href="/admin/jobs/{{ s.job_id }}">{{ s.job_id }}</a>, corrects the frame at {{ s.corrects_time }} s{% else %}-{% endif %}</td></tr>
<tr><th>ego</th><td>{% if s.ego %}{{ '%.1f' % s.ego.speed }} m/s, target {{ '%.1f' % s.ego.target_speed }} m/s{% endif %}</td></tr>
<tr><th>embedding</th><td>{{ s.encoder }} ({{ s.dim }})</td></tr></table>
<h3>Retrieved by</h3>{% if retrieved %}<ul>{% for r in retrieved %}<li><a href="/admin/runs/{{ r.run }}?case={{ r.case|urlencode }}">{{ r.run }}</a> {{ r.case }} at {{ r.time }} s</li>{% endfor %}</ul>{% else %}<p class="muted">no recorded decision used it</p>{% endif %}
<h3>Actions</h3><form method="post" action="/admin/memory/{{ s.id }}/{{ 'restore' if s.withdrawn else 'withdraw' }}" onsubmit="return confirm('Sure?')">
<button id="toggle">{{ 'Restore' if s.withdrawn else 'Withdraw' }}</button></form>
<form method="post" action="/admin/memory/{{ s.id }}/edit"><p><select name="decision">{% for d in decisions %}<option {% if d == s.decision.value %}selected{% endif %}>{{ d }}</option>{% endfor %}</select></p>
<p><textarea name="caption" rows="2" cols="50" id="edit-caption">{{ s.caption }}</textarea></p>
<p><textarea name="reasoning" rows="6" cols="50">{{ s.reasoning }}</textarea></p><button id="save">Save (re-embeds and re-indexes)</button></form>
<p><a href="/admin/memory?similar={{ s.caption|urlencode }}">Similar samples</a></p></div></div>{% endblock %}"""

RUNS = """{% extends "base.html" %}{% block title %}Runs{% endblock %}{% block body %}
<h2>Runs</h2><table id="runs"><tr><th>run</th><th>agent</th><th>cases</th><th>DS</th><th>RC</th><th>IS</th><th>failed</th></tr>
{% for r in runs %}<tr><td><a href="/admin/runs/{{ r.id }}">{{ r.id }}</a></td><td>{{ r.agent }}</td><td>{{ r.cases }}</td>
<td>{{ '%.1f' % r.ds }}</td><td>{{ '%.1f' % r.rc }}</td><td>{{ '%.1f' % r.is_ }}</td><td>{{ r.failed }}</td></tr>{% endfor %}</table>{% endblock %}"""

RUN = """{% extends "base.html" %}{% block title %}Run {{ run_id }}{% endblock %}{% block body %}
<h2>Run {{ run_id }} <span class="muted">agent {{ agent }}</span></h2>
<table id="cases"><tr><th>case</th><th>end</th><th>DS</th><th>RC</th><th>IS</th><th>infractions</th><th>fallbacks</th></tr>
{% for c in cases %}<tr><td><a href="/admin/runs/{{ run_id }}?case={{ c.case|urlencode }}">{{ c.case_id }}</a></td><td>{{ c.end_reason }}</td>
<td>{{ '%.1f' % c.ds }}</td><td>{{ '%.1f' % c.rc }}</td><td>{{ '%.1f' % c['is'] }}</td>
<td>{% for i in c.infractions %}<a href="/admin/runs/{{ run_id }}/replay.png?case={{ c.case|urlencode }}&t={{ i.time }}">{{ i.type }} {{ i.other_id or '' }} @{{ i.time }}s</a><br>{% endfor %}</td><td>{{ c.fallbacks }}</td></tr>{% endfor %}</table>
{% if frames is not none %}<h3>Timeline: {{ case }}</h3>
{% if replay %}<p><img id="replay" src="{{ replay }}" alt="bird's-eye replay" width="480"></p>{% endif %}
<table id="timeline"><tr><th>t [s]</th><th>speed</th><th>action</th><th>scene caption</th><th>reasoning</th><th>memories used</th></tr>
{% for f in frames %}<tr><td>{{ '%.1f' % f.time }}</td><td>{{ '%.1f' % f.speed }}</td><td><span class="tag {{ f.action }}">{{ f.action }}</span></td>
<td>{{ f.caption }}</td><td><pre>{{ f.reasoning[:400] }}</pre></td><td>{% for m in f.memories %}<a href="/admin/memory/{{ m }}">#{{ m }}</a> {% endfor %}</td></tr>{% endfor %}</table>{% endif %}{% endblock %}"""

JOBS = """{% extends "base.html" %}{% block title %}Reflection jobs{% endblock %}{% block body %}
<h2>Reflection jobs <span class="muted">{{ counts }}</span></h2><table id="jobs"><tr><th>job</th><th>status</th><th>attempts</th><th>event</th><th>case</th><th>error</th><th>result</th></tr>
{% for j in jobs %}<tr><td><a href="/admin/jobs/{{ j.id }}">{{ j.id }}</a></td><td>{{ j.status }}</td><td>{{ j.attempts }}</td>
<td>{{ j.event.infraction.type }} {{ j.event.infraction.other_id or '' }} @{{ j.event.infraction.time }}s</td><td>{{ j.case }}</td>
<td class="error">{{ j.error or '' }}</td><td>{{ j.result or '' }}</td></tr>{% endfor %}</table>{% endblock %}"""

JOB = """{% extends "base.html" %}{% block title %}Job {{ j.id }}{% endblock %}{% block body %}
<h2>Job {{ j.id }} <span class="tag">{{ j.status }}</span></h2><p>attempts {{ j.attempts }} · {{ j.case }}</p>
{% if j.error %}<pre class="error">{{ j.error }}</pre>{% endif %}<h3>Event</h3><pre>{{ j.event.infraction | tojson(indent=2) }}</pre>
<h3>Result</h3><pre>{{ j.result | tojson(indent=2) }}</pre><h3>History (1 Hz)</h3>
<table><tr><th>t</th><th>speed</th><th>decision</th><th>scene</th></tr>{% for f in j.event.history %}<tr><td>{{ f.time }}</td><td>{{ '%.1f' % f.speed }}</td>
<td>{{ f.action }}</td><td><pre>{{ f.scene_text }}</pre></td></tr>{% endfor %}</table>{% endblock %}"""

CHARTS = """{% extends "base.html" %}{% block title %}Charts{% endblock %}{% block body %}
<h2>DS per run</h2>{{ ds_svg | safe }}<h2>Memory growth by source</h2>{{ source_svg | safe }}
<h2>Memory growth by decision</h2>{{ decision_svg | safe }}{% endblock %}"""

env = Environment(
    loader=DictLoader({"base.html": BASE, "login.html": LOGIN, "memory.html": MEMORY, "sample.html": SAMPLE,
                       "runs.html": RUNS, "run.html": RUN, "jobs.html": JOBS, "job.html": JOB, "charts.html": CHARTS}),
    autoescape=select_autoescape(["html"]),
)
