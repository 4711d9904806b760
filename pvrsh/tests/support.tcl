# Shared by pvrsh's tcltest files: a private pvrd on an ephemeral loopback
# port with a temporary token file, and paths from the environment ctest sets.
package require tcltest
namespace import ::tcltest::*
lappend auto_path $::env(PVRSH_LIBDIR)
package require pvr

set ::bin $::env(PVR_BIN_DIR)
set ::data $::env(PVR_TEST_DATA_DIR)
set ::source $::env(PVR_SOURCE_DIR)
set ::neghip [file join $::data volumes neghip.slc]
set ::neghip_tf [file join $::source data tf neghip.tf]
set ::mpirun "mpirun --oversubscribe --allow-run-as-root"

proc make_temp_dir {} {
    set dir [file join [expr {[info exists ::env(TMPDIR)] ? $::env(TMPDIR) : "/tmp"}] pvrsh-test-[pid]-[clock clicks]]
    file mkdir $dir
    return $dir
}

proc write_token {path token} {
    set f [open $path w 0600]
    puts $f $token
    close $f
    file attributes $path -permissions 0600
}

# Starts pvrd; returns a dict: port, pid, channel, log, tokenfile.
proc start_pvrd {dir args} {
    set token [file join $dir token]
    if {![file exists $token]} { write_token $token "test-secret-[clock clicks]" }
    set log [file join $dir pvrd-[clock clicks].log]
    # The launcher is the tests' own unless the caller names one.
    if {"--mpirun" ni $args} { set args [list --mpirun $::mpirun {*}$args] }
    set chan [open |[list $::bin/pvrd --listen 127.0.0.1:0 --token-file $token {*}$args 2> $log] r]
    set line [gets $chan]
    if {![regexp {listening on 127\.0\.0\.1:([0-9]+)} $line -> port]} {
        error "pvrd did not start: $line [read_file $log]"
    }
    return [dict create port $port pid [pid $chan] channel $chan log $log tokenfile $token]
}

proc stop_pvrd {daemon} {
    catch { exec kill -TERM [dict get $daemon pid] }
    catch { close [dict get $daemon channel] }
}

# Running, and not a zombie waiting for us to reap it.
proc pvrd_alive {daemon} {
    set stat /proc/[dict get $daemon pid]/stat
    if {[catch {read_file $stat} text]} { return 0 }
    return [expr {[lindex [regsub {^.*\) } $text ""] 0] ni {Z X}}]
}

proc read_file {path} {
    set f [open $path rb]
    set d [read $f]
    close $f
    return $d
}

# Renders the reference frames with the single-process `pvr render`.
proc reference_frames {dir dataset tf size frames} {
    exec $::bin/pvr render $dataset --tf $tf --size $size --rotate 0,1,0 0,360:$frames \
        --out [file join $dir f%03d.png] --quiet
}

# The largest per-channel difference over frames, in 1/255 units.
proc max_difference {dir_a dir_b frames} {
    set worst 0.0
    for {set i 0} {$i < $frames} {incr i} {
        set name [format f%03d.png $i]
        set out [exec $::bin/pvr compare [file join $dir_a $name] [file join $dir_b $name]]
        regexp {\(([0-9.]+)/255\)} $out -> d
        if {$d > $worst} { set worst $d }
    }
    return $worst
}

proc open_session {name daemon args} {
    pvr_session $name -tokenfile [dict get $daemon tokenfile] {*}$args
    $name open 127.0.0.1:[dict get $daemon port]
    return $name
}

# Exit non-zero when a test failed, so ctest sees it.
proc finish_tests {} {
    set failed $::tcltest::numTests(Failed)
    if {[info exists ::tk_version]} {
        # Under wish, cleanupTests exits with 0 itself: report and exit here.
        puts "[file tail $::argv0]: Total $::tcltest::numTests(Total) Passed $::tcltest::numTests(Passed)\
              Skipped $::tcltest::numTests(Skipped) Failed $failed"
        exit [expr {$failed > 0}]
    }
    cleanupTests
    exit [expr {$failed > 0}]
}
