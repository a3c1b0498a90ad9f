#pragma once
// The line the workstation shows about whom and what a case is (patient, birth date, sex, study
// date and description, scanner), and the same line anonymised, for screenshots and teaching:
// then nothing that names, identifies or dates the patient or the study is left.

#include <string>

#include "flowlens/core/FlowSeries.h"

namespace flowlens::review {

// e.g. "DOE, JANE · ID 12345 · born 1970-01-31 · female · study 2026-12-01 Aorta 4D flow · SIEMENS
// Skyra 3 T"; fields the study lacks are left out. Anonymised: "anonymised · SIEMENS Skyra 3 T".
std::string patientBanner(const FlowSeries& series, bool anonymised);

// A DICOM date (YYYYMMDD) as YYYY-MM-DD; anything else as it is.
std::string isoDate(const std::string& dicomDate);

// A DICOM person name (family^given^middle^prefix^suffix) as "FAMILY, GIVEN MIDDLE".
std::string personName(const std::string& dicomName);

// A DICOM patient sex (M, F, O) in words; empty for an unknown or empty one.
std::string sexInWords(const std::string& dicomSex);

}  // namespace flowlens::review
