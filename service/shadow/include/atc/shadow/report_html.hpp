// The shadow report as one self-contained page (DIR/report.html, docs/ICD.md "Shadow report"):
// the figures with their definitions, the plots, and each alert's pair in plan and vertical view
// with its advice, for a controller or a safety manager to read offline.
#pragma once

#include <ostream>

#include "atc/shadow/recorded_traffic.hpp"
#include "atc/shadow/report_files.hpp"
#include "atc/shadow/shadow_report.hpp"

namespace atc::shadow {

/// Writes report.html of `report` to `out`: one page that needs no network (inline CSS and a
/// small inline script, the data embedded as JSON). The figures, the minima and the provenance
/// are plain HTML (a figure without data reads "no data"), and so are, when the recording has
/// time-shifted copies, their figures and a row per copy; the script draws the alerts by hour
/// of day (UTC) against the flights seen in that hour, the lead-time histogram, a map of the
/// tracks (about one point per 30 s) with the pairs' positions at detection coloured by outcome,
/// the alert table (a nuisance with its cause), and for the alert chosen in it (the first at load)
/// its pair in plan and vertical view from 120 s before detection to 120 s after the later of its
/// end and its predicted loss (about one point per 10 s), with the positions at detection and the
/// closest approach in plan marked. When the script has drawn all of it, it sets
/// `document.body.dataset.rendered` to "ok". Every text of the data (track ids, advice) is escaped.
/// `traffic` is the traffic that `report` was evaluated on (its epoch, its tracks); an alert's
/// aircraft missing from it is drawn without a track. About 31 bytes per track point drawn (a point
/// per sample of 10 s surveillance) and 0.4 kB per alert: the Switzerland day's recording (842
/// flights, 383 flight hours, 1,177 alerts) gives 4.8 MB. Throws what `out` throws.
void write_report_html(std::ostream& out, const ShadowReport& report,
                       const RecordedTraffic& traffic, const ReportSettings& settings,
                       const ReportProvenance& provenance);

}  // namespace atc::shadow
