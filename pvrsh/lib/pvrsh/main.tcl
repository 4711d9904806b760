# pvrsh's start-up: the pvr package, ~/.pvrshrc, then a batch script or an
# interactive prompt that keeps the event loop running (so images arrive
# while the user types, also in tclsh).
lappend auto_path [file dirname [file dirname [file normalize [info script]]]]
package require pvr

set rc [file join [expr {[info exists env(HOME)] ? $env(HOME) : "."}] .pvrshrc]
if {[file readable $rc]} {
    if {[catch {uplevel #0 [list source $rc]} message]} {
        puts stderr "pvrsh: $rc: $message"
        exit 2
    }
}

if {[llength $argv] > 0} {
    set argv0 [lindex $argv 0]
    set argv [lrange $argv 1 end]
    set argc [llength $argv]
    if {[catch {uplevel #0 [list source $argv0]} message options]} {
        puts stderr "pvrsh: $argv0: $message"
        puts stderr [dict get $options -errorinfo]
        exit 1
    }
    # A batch script in tclsh ends here; under wish its windows stay up.
    if {![info exists tk_version]} { exit 0 }
    return
}

if {[info exists tk_version]} return  ;# wish reads commands from stdin itself

proc ::pvrsh::prompt {} {
    puts -nonewline "pvrsh% "
    flush stdout
}
namespace eval ::pvrsh { variable command "" }
proc ::pvrsh::read_line {} {
    variable command
    if {[gets stdin line] < 0} {
        if {[eof stdin]} { exit 0 }
        return
    }
    append command $line \n
    if {![info complete $command]} return
    set code [catch {uplevel #0 $command} result]
    set command ""
    if {$code} {
        puts stderr $result
    } elseif {$result ne ""} {
        puts $result
    }
    prompt
}
set tcl_interactive 1
fconfigure stdin -blocking 0 -buffering line
fileevent stdin readable ::pvrsh::read_line
::pvrsh::prompt
vwait forever
