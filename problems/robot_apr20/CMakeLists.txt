# The APR 20 robot (Segla, Kalker-Kalkman and Schwab 1998): its model and the direct
# transcription of the paper's equations that the model is checked and timed against
# (gfobench::problems), its force views in the report (gfobench::report) and GOOD's interval
# reduction in the studio (gfobench::studio). Added once the three targets exist.
target_sources(gfo_problems PRIVATE robot_apr20.cpp reference.cpp)
target_sources(gfo_report PRIVATE report_section.cpp)
target_sources(gfo_studio PRIVATE studio_lesson.cpp)
