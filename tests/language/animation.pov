// povray: +KFI1 +KFF5 +KI0 +KF2 +SF3 +EF3
// nullray: +KFI1 +KFF5 +KI0 +KF2 --frame 3
// POV-Ray's animation values at frame 3 of 1...5, clock from 0 to 2.
#version 3.7;
#debug "@@begin\n"
#debug concat("clock ", str(clock, 0, 3), " clock_on ", str(clock_on, 0, 0), "\n")
#debug concat("frame_number ", str(frame_number, 0, 0), " clock_delta ", str(clock_delta, 0, 3), "\n")
#debug concat("frames ", str(initial_frame, 0, 0), " ", str(final_frame, 0, 0), " clocks ",
              str(initial_clock, 0, 3), " ", str(final_clock, 0, 3), "\n")
#debug "@@end\n"
