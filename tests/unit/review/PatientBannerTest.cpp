// The patient line the workstation shows, and that anonymising it leaves nothing that names,
// identifies or dates the patient or the study.

#include <gtest/gtest.h>

#include "flowlens/review/PatientBanner.h"

using namespace flowlens;
using namespace flowlens::review;

namespace {

FlowSeries studyOf(const std::string& name) {
  FlowSeries s;
  s.patient = {name, "PID-4711", "19700131", "F"};
  s.study.studyDate = "20261201";
  s.study.studyDescription = "Aorta 4D flow";
  s.study.manufacturer = "SIEMENS";
  s.study.modelName = "Skyra";
  s.study.fieldStrengthT = 3.0;
  return s;
}

}  // namespace

TEST(PatientBanner, ShowsWhomAndWhatInReadableForm) {
  EXPECT_EQ(patientBanner(studyOf("DOE^JANE^MARIE^DR"), false),
            "DOE, JANE MARIE · ID PID-4711 · born 1970-01-31 · female · study 2026-12-01 Aorta 4D "
            "flow · SIEMENS Skyra 3 T");
  // Ideographic and phonetic forms after '=' are not shown; missing fields are left out.
  FlowSeries bare;
  bare.patient.name = "YAMADA^TARO=山田^太郎";
  EXPECT_EQ(patientBanner(bare, false), "YAMADA, TARO");
}

TEST(PatientBanner, AnonymisedKeepsOnlyTheScanner) {
  const std::string banner = patientBanner(studyOf("DOE^JANE"), true);
  EXPECT_EQ(banner, "anonymised · SIEMENS Skyra 3 T");
  for (const char* secret : {"DOE", "JANE", "PID-4711", "1970", "2026", "Aorta"})
    EXPECT_EQ(banner.find(secret), std::string::npos) << secret;
}

TEST(PatientBanner, DicomDatesReadAsIsoDates) {
  EXPECT_EQ(isoDate("20261215"), "2026-12-15");
  EXPECT_EQ(isoDate("2026.12.15"), "2026.12.15");  // not DA: as it is
  EXPECT_EQ(isoDate(""), "");
}
