# pvr_session: the PVR session object of the dissertation's section 7.2.1
# (Table 2, Figure 42). A session binds to a pvrd, keeps the rendering
# settings, and receives images asynchronously (fileevent): they arrive while
# the user types, and several sessions run at once. Framing, RLE decoding and
# image files are the C++ half's (::pvr::wire, pvr_tcl.cpp).

namespace eval ::pvr {
    variable nextSession 0
    # Defaults for every new session; ~/.pvrshrc may change them, e.g.
    #   set ::pvr::defaults(-port) 7470 ; set ::pvr::defaults(-nodes) 8
    variable defaults
    array set defaults [list \
        -host 127.0.0.1 -port 7470 -nodes 0 \
        -tokenfile [file join [expr {[info exists ::env(HOME)] ? $::env(HOME) : "."}] .pvr token] \
        -timeout 600000 -window {} -callback {} -tincallback {} -file {} -dir {} -pattern frame%03d.png]
    variable methods {cget close configure destroy image list open performance render set tin wait}
    variable setOptions [dict keys [::pvr::wire::set_options]]
    # The options naming files on the renderer's host, and this host's name (a
    # relative path is sent absolute when pvrd runs here, refused otherwise).
    variable pathOptions {-dataset -tf -q -dem -features -path -keep}
    # tin's options, from the table pvrd reads them with (session/tin_request.cpp):
    # name -> {kind choices to_pvrd expected help}; -out and -georef are pvrsh's own.
    variable tinSpecs [::pvr::wire::tin_options]
    variable tinOptions [dict keys $tinSpecs]
    variable clientHost [info hostname]
}

# Tcl's own phrasing for a value outside a list: "a, b, or c".
proc ::pvr::OneOf {items} {
    if {[llength $items] == 1} { return [lindex $items 0] }
    if {[llength $items] == 2} { return "[lindex $items 0] or [lindex $items 1]" }
    return "[join [lrange $items 0 end-1] {, }], or [lindex $items end]"
}

proc ::pvr::WrongArgs {usage} {
    return -code error -errorcode {TCL WRONGARGS} "wrong # args: should be \"$usage\""
}

# Every error the package raises carries an errorCode: Tcl's own for argument
# errors (WrongArgs, BadOption), PVR KIND for the rest, KIND one of VALUE (a bad
# argument value), STATE (not open, nothing received yet), CONNECT, TOKEN,
# TIMEOUT, RENDER (a render failed) and REMOTE (pvrd refused a request).
proc ::pvr::Fail {kind message} {
    return -code error -errorcode [list PVR $kind] $message
}

proc ::pvr::BadOption {what value choices} {
    return -code error -errorcode [list TCL LOOKUP INDEX $what $value] \
        "bad $what \"$value\": must be [OneOf $choices]"
}

# pvr_session name ?-option value ...?: creates the session command `name`.
# The token file a new session reads: $PVR_TOKEN_FILE when it is set (read at
# each session's creation), else the default (~/.pvr/token unless ~/.pvrshrc says).
proc ::pvr::default_token_file {} {
    if {[info exists ::env(PVR_TOKEN_FILE)] && $::env(PVR_TOKEN_FILE) ne ""} { return $::env(PVR_TOKEN_FILE) }
    return $::pvr::defaults(-tokenfile)
}

proc ::pvr_session {args} {
    if {[llength $args] < 1 || [llength $args] % 2 != 1} {
        ::pvr::WrongArgs "pvr_session name ?-option value ...?"
    }
    set name [lindex $args 0]
    if {[llength [namespace eval :: [list info commands $name]]]} {
        ::pvr::Fail VALUE "pvr_session: a command named \"$name\" already exists"
    }
    set ns ::pvr::s[incr ::pvr::nextSession]
    namespace eval $ns {}
    foreach {k v} [array get ::pvr::defaults] { set ${ns}::opt($k) $v }
    set ${ns}::opt(-tokenfile) [::pvr::default_token_file]
    set ${ns}::name $name
    set ${ns}::sock {}
    set ${ns}::decoder {}
    set ${ns}::nextId 0
    set ${ns}::pendingSettings {}
    set ${ns}::renders [dict create]
    set ${ns}::finished [dict create]
    set ${ns}::framesReceived 0
    set ${ns}::tinTrianglesReceived 0
    set ${ns}::bytesReceived 0
    set ${ns}::lastError {}
    set ${ns}::fileChannel {}
    set ${ns}::serverSession {}
    set ${ns}::serverHost {}
    interp alias {} $name {} ::pvr::Dispatch $ns
    if {[llength $args] > 1} { ::pvr::Configure $ns {*}[lrange $args 1 end] }
    return $name
}

proc ::pvr::Dispatch {ns args} {
    variable methods
    upvar #0 ${ns}::name name
    if {[llength $args] < 1} { WrongArgs "$name option ?arg ...?" }
    set rest [lrange $args 1 end]
    # Unique prefixes as Tcl_GetIndexFromObj takes them (:s ren for :s render).
    set method [::tcl::prefix match -message option $methods [lindex $args 0]]
    return [uplevel 1 [list ::pvr::M_$method $ns {*}$rest]]
}

# ---- cget / configure: the session's own options (where and how) --------------

proc ::pvr::M_cget {ns args} {
    upvar #0 ${ns}::name name ${ns}::opt opt
    if {[llength $args] != 1} { WrongArgs "$name cget option" }
    set o [lindex $args 0]
    if {![info exists opt($o)]} { BadOption option $o [lsort [array names opt]] }
    return $opt($o)
}

proc ::pvr::M_configure {ns args} {
    upvar #0 ${ns}::name name ${ns}::opt opt
    if {[llength $args] == 0} {
        set out {}
        foreach o [lsort [array names opt]] { lappend out [list $o $::pvr::defaults($o) $opt($o)] }
        return $out
    }
    if {[llength $args] == 1} {
        set o [lindex $args 0]
        if {![info exists opt($o)]} { BadOption option $o [lsort [array names opt]] }
        return [list $o $::pvr::defaults($o) $opt($o)]
    }
    if {[llength $args] % 2} { WrongArgs "$name configure ?-option value ...?" }
    Configure $ns {*}$args
}

proc ::pvr::Configure {ns args} {
    upvar #0 ${ns}::opt opt
    foreach {o v} $args {
        if {![info exists opt($o)]} { BadOption option $o [lsort [array names opt]] }
    }
    foreach {o v} $args {
        switch -- $o {
            -port {
                if {![string is integer -strict $v] || $v < 0 || $v > 65535} {
                    ::pvr::Fail VALUE "expected a port number in 0..65535 but got \"$v\""
                }
            }
            -nodes - -timeout {
                if {![string is integer -strict $v] || $v < 0} {
                    ::pvr::Fail VALUE "expected a non-negative integer for $o but got \"$v\""
                }
            }
            -window { if {$v ne ""} { CheckPhoto $v } }
            -file { OpenStreamFile $ns $v }
            -dir { if {$v ne ""} { file mkdir $v } }
            -pattern {
                if {[catch {format $v 0}]} {
                    ::pvr::Fail VALUE "bad -pattern \"$v\": expected one integer conversion such as frame%03d.png"
                }
            }
        }
        set opt($o) $v
    }
    return
}

proc ::pvr::CheckPhoto {photo} {
    if {[catch {image type $photo} type] || $type ne "photo"} {
        ::pvr::Fail VALUE "image window: \"$photo\" is not a Tk photo image (create one with: image create photo $photo)"
    }
}

proc ::pvr::OpenStreamFile {ns path} {
    upvar #0 ${ns}::fileChannel chan
    if {$chan ne ""} { close $chan; set chan {} }
    if {$path eq ""} return
    set chan [open $path wb]
}

# ---- Table 2 ---------------------------------------------------------------

proc ::pvr::M_image {ns args} {
    upvar #0 ${ns}::name name
    set kinds {callback dir file window}
    if {[llength $args] < 2 || [llength $args] > 3} { WrongArgs "$name image callback|dir|file|window value" }
    lassign $args kind value pattern
    if {$kind ni $kinds} { BadOption option $kind $kinds }
    if {[llength $args] == 3 && $kind ne "dir"} { WrongArgs "$name image $kind value" }
    Configure $ns -$kind $value
    if {$pattern ne ""} { Configure $ns -pattern $pattern }
    return
}

proc ::pvr::M_open {ns args} {
    upvar #0 ${ns}::name name ${ns}::opt opt ${ns}::sock sock
    if {[llength $args] != 1} { WrongArgs "$name open host:port" }
    set where [lindex $args 0]
    if {[regexp {^(.*):([0-9]+)$} $where -> host port]} {
        Configure $ns -host $host -port $port
    } elseif {$where ne ""} {
        Configure $ns -host $where
    }
    if {$sock ne ""} { ::pvr::Fail STATE "$name is already open on $opt(-host):$opt(-port): close it first" }
    set token [ReadToken $opt(-tokenfile)]
    if {[catch {socket $opt(-host) $opt(-port)} s]} {
        ::pvr::Fail CONNECT "$name open: cannot connect to $opt(-host):$opt(-port): $s"
    }
    set sock $s
    chan configure $sock -translation binary -blocking 0 -buffering none
    set ${ns}::decoder [::pvr::wire::decoder]
    fileevent $sock readable [list ::pvr::Receive $ns]
    if {[catch {
        Call $ns HELLO [::pvr::wire::encode hello $::pvr::wire::protocol_version $::pvr::wire::protocol_version "pvrsh [info patchlevel]"]
        set reply [Call $ns AUTH [::pvr::wire::encode text $token]]
        set welcome [::pvr::wire::json [::pvr::wire::decode text $reply]]
        set ${ns}::serverSession [dict get $welcome session]
        set ${ns}::serverHost [expr {[dict exists $welcome host] ? [dict get $welcome host] : ""}]
        Call $ns OPEN [::pvr::wire::encode open $opt(-nodes) ""]
        upvar #0 ${ns}::pendingSettings pending
        if {[llength $pending]} {
            set list $pending
            set pending {}
            Call $ns SET [::pvr::wire::encode set [ResolvePaths $ns $list]]
        }
    } message options]} {
        Disconnect $ns $message
        return -options $options $message
    }
    return
}

proc ::pvr::ReadToken {path} {
    if {![file readable $path]} {
        ::pvr::Fail TOKEN "cannot read the token file \"$path\" (pvrd creates it on its first start; or configure -tokenfile)"
    }
    if {$::tcl_platform(platform) eq "unix" && ([file attributes $path -permissions] & 077)} {
        ::pvr::Fail TOKEN "the token file \"$path\" may be read or written by others: run chmod 600 on it"
    }
    set f [open $path r]
    set token [string trim [gets $f]]
    close $f
    return $token
}

proc ::pvr::M_close {ns args} {
    upvar #0 ${ns}::name name ${ns}::sock sock
    if {[llength $args] != 0} { WrongArgs "$name close" }
    if {$sock eq ""} return
    catch { Call $ns CLOSE {} }
    catch { Send $ns BYE {} }
    Disconnect $ns "closed"
    return
}

proc ::pvr::M_destroy {ns args} {
    upvar #0 ${ns}::name name
    if {[llength $args] != 0} { WrongArgs "$name destroy" }
    catch { M_close $ns }
    OpenStreamFile $ns ""
    interp alias {} $name {}
    namespace delete $ns
    return
}

proc ::pvr::M_set {ns args} {
    variable setOptions
    upvar #0 ${ns}::name name ${ns}::sock sock ${ns}::pendingSettings pending
    if {[llength $args] == 0 || [llength $args] % 2} { WrongArgs "$name set option value ?option value ...?" }
    foreach {o v} $args {
        if {$o ni $setOptions} { BadOption option $o $setOptions }
    }
    if {$sock eq ""} {
        lappend pending {*}$args  ;# checked by pvrd when the session opens
        return
    }
    Call $ns SET [::pvr::wire::encode set [ResolvePaths $ns $args]]
    return
}

# Files are opened on pvrd's host: a relative path becomes absolute when pvrd
# runs on this host (same host name), and is refused when it does not.
proc ::pvr::ResolvePaths {ns settings} {
    variable pathOptions
    variable clientHost
    upvar #0 ${ns}::serverHost serverHost
    set out {}
    foreach {o v} $settings {
        # A single relative word: not gen:..., not an inline transfer-function list.
        if {$o in $pathOptions && $v ne "" && ![string match gen:* $v] && [string first "\{" $v] < 0 &&
            [llength $v] == 1 && [file pathtype $v] eq "relative"} {
            if {$serverHost eq $clientHost} {
                set v [file normalize $v]
            } else {
                ::pvr::Fail VALUE "$o: \"$v\" is a relative path, but files are opened on the renderer's host\
                    \"$serverHost\", not this one (\"$clientHost\"): give the path there, from /"
            }
        }
        lappend out $o $v
    }
    return $out
}

# render rotate|rotation X,Y,Z S,E:N: N frames at S + i (E - S) / N degrees.
# render time FIRST,LAST[:STRIDE] ?rotate X,Y,Z A0,A1?: a time series' steps
# FIRST to LAST (LAST included), one frame a step; a rotation spans them (frame
# i at A0 + i (A1 - A0) / N). While it runs, ::pvr::result holds the step and
# frame shown last; once done, the server's statistics with each frame's step and time.
# render path FILE: a camera path's frames (the file where pvrd runs; its key
# views interpolated, docs/user-guide.md). render translate DX,DY,DZ N: N frames
# of the view moved by DX,DY,DZ in all.
proc ::pvr::M_render {ns args} {
    upvar #0 ${ns}::name name ${ns}::sock sock ${ns}::renders renders
    set kind [lindex $args 0]
    if {$kind ni {rotate rotation time path translate}} {
        if {[llength $args] == 0} { WrongArgs "$name render rotate X,Y,Z S,E:N | time FIRST,LAST?:STRIDE? ... | path FILE | translate DX,DY,DZ N" }
        BadOption option $kind {rotate rotation time path translate}
    }
    if {$kind in {path translate}} {
        if {$kind eq "path" && [llength $args] != 2} { WrongArgs "$name render path FILE" }
        if {$kind eq "translate" && [llength $args] != 3} { WrongArgs "$name render translate DX,DY,DZ N" }
        if {$sock eq ""} { ::pvr::Fail STATE "$name is not open: $name open host:port first" }
        if {$kind eq "path"} {
            set file [lindex [ResolvePaths $ns [list -path [lindex $args 1]]] 1]
            set frames 0  ;# as many as the path gives: pvrd reads it
            set payload [::pvr::wire::encode render 0 1 0 0 0 0 "" $file]
        } else {
            lassign $args -> offset frames
            set d [split $offset ,]
            if {[llength $d] != 3 || ![string is double -strict [lindex $d 0]] || ![string is double -strict [lindex $d 1]] ||
                ![string is double -strict [lindex $d 2]]} {
                ::pvr::Fail VALUE "bad offset \"$offset\": must be DX,DY,DZ"
            }
            if {![string is integer -strict $frames] || $frames < 1} {
                ::pvr::Fail VALUE "bad frame count \"$frames\": must be a positive integer"
            }
            set payload [::pvr::wire::encode render 0 1 0 0 0 $frames "" "" "$offset $frames"]
        }
        set id [Send $ns RENDER $payload]
        dict set renders $id [dict create frames $frames received 0 started [clock milliseconds]]
        return $id
    }
    set usage [expr {$kind eq "time" ? "$name render time FIRST,LAST?:STRIDE? ?rotate X,Y,Z A0,A1?"
                                     : "$name render $kind X,Y,Z S,E:N"}]
    set time {}
    if {$kind eq "time"} {
        if {[llength $args] != 2 && [llength $args] != 5} { WrongArgs $usage }
        set steps [lindex $args 1]
        if {![regexp {^([0-9]+),([0-9]+)(?::([0-9]+))?$} $steps -> first last stride] || $last < $first ||
            ($stride ne "" && $stride < 1)} {
            ::pvr::Fail VALUE "bad steps \"$steps\": must be FIRST,LAST or FIRST,LAST:STRIDE (step indices, LAST >= FIRST)"
        }
        if {$stride eq ""} { set stride 1 }
        set frames [expr {($last - $first) / $stride + 1}]
        set time $first:$last:$stride
        set axis 0,1,0
        set start 0
        set end 0
        if {[llength $args] == 5} {
            lassign [lrange $args 2 end] rotate axis angles
            if {$rotate ni {rotate rotation}} { BadOption option $rotate {rotate rotation} }
            if {![regexp {^([^,:]+),([^,:]+)$} $angles -> start end] || ![string is double -strict $start] ||
                ![string is double -strict $end]} {
                ::pvr::Fail VALUE "bad angles \"$angles\": must be A0,A1 (degrees over the steps)"
            }
        }
    } else {
        if {[llength $args] != 3} { WrongArgs $usage }
        lassign $args kind axis range
        if {![regexp {^([^,:]+),([^,:]+):([0-9]+)$} $range -> start end frames] ||
            ![string is double -strict $start] || ![string is double -strict $end] || $frames < 1} {
            ::pvr::Fail VALUE "bad range \"$range\": must be S,E:N with N a positive integer"
        }
    }
    set a [split $axis ,]
    if {[llength $a] != 3 || ![string is double -strict [lindex $a 0]] || ![string is double -strict [lindex $a 1]] ||
        ![string is double -strict [lindex $a 2]]} {
        ::pvr::Fail VALUE "bad axis \"$axis\": must be X,Y,Z"
    }
    if {$sock eq ""} { ::pvr::Fail STATE "$name is not open: $name open host:port first" }
    set id [Send $ns RENDER [::pvr::wire::encode render {*}$a $start $end $frames {*}[expr {$time eq "" ? {} : [list $time]}]]]
    dict set renders $id [dict create frames $frames received 0 started [clock milliseconds]]
    if {$time ne ""} { dict set renders $id steps [list $first $stride] }
    return $id
}

# tin -dem FILE (-epsilon E | -hierarchy E1,E2,...) ?-option value ...?: runs
# `pvr tin` where the DEM lives (pvrd's host) and streams the TIN back; with
# -out, writes it as it arrives, with pvr tin's own writer (the same file). Returns
# at once, like render; `wait` waits for it, ::pvr::result holds its statistics.
proc ::pvr::M_tin {ns args} {
    variable tinOptions
    variable tinSpecs
    upvar #0 ${ns}::name name ${ns}::sock sock ${ns}::renders renders
    set usage "$name tin -dem file (-epsilon e | -hierarchy e1,e2,...) ?-option value ...?"
    if {[llength $args] < 2 || [llength $args] % 2} { WrongArgs $usage }
    set out {}
    set georef 0
    set send {}
    set levels 0
    foreach {o v} $args {
        if {$o ni $tinOptions} { BadOption option $o $tinOptions }
        lassign [dict get $tinSpecs $o] kind choices to_pvrd expected
        switch -- $kind {
            real {
                if {![string is double -strict $v] || $v < 0} {
                    ::pvr::Fail VALUE "expected a non-negative number for $o but got \"$v\""
                }
            }
            choice { if {$v ni $choices} { BadOption [string range $o 1 end] $v [lsort $choices] } }
            boolean {
                if {![string is boolean -strict $v]} { ::pvr::Fail VALUE "expected a boolean for $o but got \"$v\"" }
                set v [expr {$v ? 1 : 0}]
            }
        }
        switch -- $o {
            -epsilon { set levels 1 }
            -hierarchy {
                set levels [llength [split $v ,]]
                foreach e [split $v ,] {
                    if {![string is double -strict $e] || $e < 0} {
                        ::pvr::Fail VALUE "bad -hierarchy \"$v\": must be decreasing non-negative numbers E1,E2,..."
                    }
                }
            }
            -out {
                if {$v ne "" && [string tolower [file extension $v]] ni {.obj .ply .off}} {
                    ::pvr::Fail VALUE "bad -out \"$v\": a TIN file is .obj, .ply or .off"
                }
                set out $v
            }
            -georef { set georef $v }
        }
        if {$to_pvrd} { lappend send $o $v }
    }
    if {![dict exists $send -dem] || $levels == 0} { WrongArgs $usage }
    if {$sock eq ""} { ::pvr::Fail STATE "$name is not open: $name open host:port first" }
    if {$out ne ""} { file mkdir [file dirname [file normalize $out]] }
    set writer [::pvr::wire::tin_writer $out $georef $levels]
    if {[catch {Send $ns TIN [::pvr::wire::encode tin [ResolvePaths $ns $send]]} id options]} {
        rename $writer {}
        return -options $options $id
    }
    dict set renders $id [dict create kind tin frames 1 received 0 writer $writer started [clock milliseconds]]
    return $id
}

proc ::pvr::TinPart {ns id payload} {
    upvar #0 ${ns}::renders renders
    if {![dict exists $renders $id]} return
    lassign [[dict get $renders $id writer] part $payload] level epsilon triangles
    set before [expr {[dict exists $renders $id triangles] ? [dict get $renders $id triangles] : 0}]
    incr ${ns}::tinTrianglesReceived [expr {$triangles - $before}]
    dict set renders $id triangles $triangles
}

proc ::pvr::M_performance {ns args} {
    upvar #0 ${ns}::name name ${ns}::sock sock
    set usage "$name performance memory cluster | comp cluster latency"
    switch -- [join $args " "] {
        "memory cluster" - "comp cluster latency" {}
        default {
            if {[llength $args] == 0} { WrongArgs $usage }
            set first [lindex $args 0]
            if {$first ni {comp memory}} { BadOption option $first {comp memory} }
            WrongArgs $usage
        }
    }
    if {$sock eq ""} { ::pvr::Fail STATE "$name is not open: $name open host:port first" }
    set reply [Call $ns PERF [::pvr::wire::encode text [join $args " "]]]
    return [::pvr::wire::json [::pvr::wire::decode text $reply]]
}

proc ::pvr::M_list {ns args} {
    upvar #0 ${ns}::name name ${ns}::opt opt ${ns}::sock sock
    if {$args ne "status"} {
        if {[llength $args] != 1} { WrongArgs "$name list status" }
        BadOption option [lindex $args 0] {status}
    }
    set status [dict create session $name connected [expr {$sock ne ""}] host $opt(-host) port $opt(-port) \
        nodes $opt(-nodes) frames_received [set ${ns}::framesReceived] bytes_received [set ${ns}::bytesReceived] \
        tin_triangles_received [set ${ns}::tinTrianglesReceived] \
        renders_pending [dict size [set ${ns}::renders]] last_error [set ${ns}::lastError] \
        pending_settings [set ${ns}::pendingSettings]]
    if {$sock ne ""} {
        dict set status server [::pvr::wire::json [::pvr::wire::decode text [Call $ns STATUS [::pvr::wire::encode text ""]]]]
    }
    return $status
}

# wait ?-timeout ms?: until every render of the session is done. A failed
# render raises its error; a timeout raises too (renders stay pending).
proc ::pvr::M_wait {ns args} {
    upvar #0 ${ns}::name name ${ns}::opt opt
    set timeout $opt(-timeout)
    if {[llength $args] == 2 && [lindex $args 0] eq "-timeout"} {
        set timeout [lindex $args 1]
        if {![string is integer -strict $timeout] || $timeout < 0} {
            ::pvr::Fail VALUE "expected a non-negative number of milliseconds but got \"$timeout\""
        }
    } elseif {[llength $args] != 0} {
        if {[llength $args] == 2} { BadOption option [lindex $args 0] {-timeout} }
        WrongArgs "$name wait ?-timeout ms?"
    }
    set deadline [expr {[clock milliseconds] + $timeout}]
    while {[dict size [set ${ns}::renders]] > 0} {
        set left [expr {$deadline - [clock milliseconds]}]
        if {$left <= 0} {
            set got 0; set want 0
            dict for {id r} [set ${ns}::renders] { incr got [dict get $r received]; incr want [dict get $r frames] }
            ::pvr::Fail TIMEOUT "$name wait: timed out after $timeout ms ($got of $want frames received)"
        }
        set timer [after $left [list set ${ns}::wake timeout]]
        vwait ${ns}::wake
        after cancel $timer
    }
    # Report the first failure since the last wait.
    set failures [set ${ns}::finished]
    set ${ns}::finished [dict create]
    dict for {id result} $failures {
        if {[dict exists $result error]} {
            ::pvr::Fail [expr {[dict exists $result kind] ? [dict get $result kind] : "RENDER"}] [dict get $result error]
        }
    }
    return [set ${ns}::framesReceived]
}

proc ::pvr::SessionNamespace {session} {
    set target [interp alias {} $session]
    if {[lindex $target 0] ne "::pvr::Dispatch"} { ::pvr::Fail VALUE "\"$session\" is not a pvr_session" }
    return [lindex $target 1]
}

# The result of the last finished render (its timing and model) or TIN (its
# statistics): a dict from the server's JSON; a list of them for a TIN hierarchy.
proc ::pvr::result {session} {
    set ns [SessionNamespace $session]
    if {![info exists ${ns}::lastResult]} { ::pvr::Fail STATE "$session has finished no render yet" }
    return [set ${ns}::lastResult]
}

# ---- the wire --------------------------------------------------------------

proc ::pvr::Send {ns type payload} {
    upvar #0 ${ns}::sock sock ${ns}::nextId nextId
    if {$sock eq ""} { ::pvr::Fail STATE "the session is not open" }
    set id [incr nextId]
    if {[catch {puts -nonewline $sock [::pvr::wire::frame $type $id 0 $payload]} message]} {
        Disconnect $ns "cannot send to pvrd: $message"
        ::pvr::Fail CONNECT "cannot send to pvrd: $message"
    }
    return $id
}

# Sends a request and waits (serving other events) for its reply payload.
proc ::pvr::Call {ns type payload} {
    upvar #0 ${ns}::opt opt
    set id [Send $ns $type $payload]
    set ${ns}::calling($id) 1
    set var ${ns}::reply($id)
    set timer [after $opt(-timeout) [list set $var [list timeout ""]]]
    vwait $var
    after cancel $timer
    lassign [set $var] kind value
    unset $var ${ns}::calling($id)
    switch -- $kind {
        ok { return $value }
        timeout { ::pvr::Fail TIMEOUT "pvrd did not answer $type within $opt(-timeout) ms" }
        default { ::pvr::Fail REMOTE $value }
    }
}

proc ::pvr::Receive {ns} {
    upvar #0 ${ns}::sock sock ${ns}::decoder decoder
    if {$sock eq ""} return
    if {[catch {read $sock} data]} {
        Disconnect $ns "connection lost: $data"
        return
    }
    incr ${ns}::bytesReceived [string length $data]
    if {[catch {$decoder feed $data} frames]} {
        Disconnect $ns $frames
        return
    }
    foreach f $frames {
        if {[catch {Deliver $ns {*}$f} message]} {
            set ${ns}::lastError $message
            after idle [list return -code error $message]  ;# reported by bgerror, the session goes on
        }
        if {[set ${ns}::sock] eq ""} return
    }
    if {[eof $sock]} {
        catch {$decoder finish}
        Disconnect $ns "pvrd closed the connection"
    }
}

proc ::pvr::Deliver {ns type id flags payload} {
    upvar #0 ${ns}::renders renders
    switch -- $type {
        IMAGE { Image $ns $id $payload }
        TIN_PART {
            if {[catch {TinPart $ns $id $payload} message]} {
                catch { Send $ns BYE {} }
                Disconnect $ns $message  ;# a stream that breaks the protocol: as for a bad frame
            }
        }
        ERROR {
            lassign [::pvr::wire::decode error $payload] code message
            if {[info exists ${ns}::calling($id)]} {
                set ${ns}::reply($id) [list error $message]
            } elseif {[dict exists $renders $id] && [dict exists [dict get $renders $id] writer]} {
                Finish $ns $id [dict create error "tin failed: $message" kind TIN]
            } elseif {[dict exists $renders $id]} {
                Finish $ns $id [dict create error "render failed: $message"]
            } else {
                set ${ns}::lastError $message
                if {$id == 0} { Disconnect $ns "pvrd: $message" }
            }
        }
        BYE { Disconnect $ns "pvrd said goodbye" }
        default {
            if {[dict exists $renders $id] && $type eq "STATUS" && [dict exists [dict get $renders $id] writer]} {
                TinDone $ns $id [::pvr::wire::json [::pvr::wire::decode text $payload]]
            } elseif {[dict exists $renders $id] && $type eq "STATUS"} {
                set result [::pvr::wire::json [::pvr::wire::decode text $payload]]
                if {[dict exists $result steps] && [llength [dict get $result steps]]} {
                    dict set result step [dict get [lindex [dict get $result steps] end] step]
                }
                set ${ns}::lastResult $result
                Finish $ns $id [dict create result $result]
            } elseif {[info exists ${ns}::calling($id)]} {
                set ${ns}::reply($id) [list ok $payload]
            }
        }
    }
}

# A TIN's end: its files complete, its statistics the result (one level: its
# dict; a hierarchy: a list of them), the callback told of each level.
proc ::pvr::TinDone {ns id status} {
    upvar #0 ${ns}::opt opt ${ns}::name name
    set levels [dict get $status levels]
    set result [expr {[llength $levels] == 1 ? [lindex $levels 0] : $levels}]
    if {[catch {[dict get [set ${ns}::renders] $id writer] close} message]} {
        Finish $ns $id [dict create error "tin failed: $message" kind TIN]
        return
    }
    set ${ns}::lastResult $result
    Finish $ns $id [dict create result $result]
    if {$opt(-tincallback) ne ""} {
        set level 0
        foreach stats $levels { uplevel #0 [list {*}$opt(-tincallback) $name $level $stats]; incr level }
    }
}

proc ::pvr::Finish {ns id result} {
    upvar #0 ${ns}::renders renders ${ns}::finished finished
    if {[dict exists $renders $id writer]} {
        set writer [dict get $renders $id writer]
        catch { $writer close }
        rename $writer {}
    }
    dict unset renders $id
    dict set finished $id $result
    if {[dict exists $result error]} { set ${ns}::lastError [dict get $result error] }
    set ${ns}::wake done
}

proc ::pvr::Image {ns id payload} {
    upvar #0 ${ns}::opt opt ${ns}::renders renders ${ns}::name name
    lassign [::pvr::wire::image info $payload] frame width height
    incr ${ns}::framesReceived
    if {[dict exists $renders $id]} { dict with renders $id { incr received } }
    # A series' frame: the step it shows is ::pvr::result's while the render runs.
    if {[dict exists $renders $id steps]} {
        lassign [dict get $renders $id steps] first stride
        set ${ns}::lastResult [dict create frame $frame step [expr {$first + $frame * $stride}] running 1]
    }
    if {$opt(-window) ne ""} { ::pvr::wire::image photo $payload $opt(-window) }
    if {[set ${ns}::fileChannel] ne ""} {
        puts -nonewline [set ${ns}::fileChannel] [::pvr::wire::frame IMAGE $id 1 $payload]
    }
    if {$opt(-dir) ne ""} {
        ::pvr::wire::image save $payload [file join $opt(-dir) [format $opt(-pattern) $frame]]
    }
    set ${ns}::lastImage $payload
    if {$opt(-callback) ne ""} {
        uplevel #0 [list {*}$opt(-callback) $name $frame $width $height]
    }
}

proc ::pvr::Disconnect {ns why} {
    upvar #0 ${ns}::sock sock ${ns}::renders renders
    if {$sock ne ""} {
        catch { fileevent $sock readable {} }
        catch { close $sock }
        set sock {}
    }
    catch { rename [set ${ns}::decoder] {} }
    set ${ns}::decoder {}
    if {$why ne "closed"} { set ${ns}::lastError $why }
    # Wake every Call and wait still pending.
    foreach id [dict keys $renders] { Finish $ns $id [dict create error "render failed: $why"] }
    foreach id [array names ${ns}::calling] {
        if {![info exists ${ns}::reply($id)]} { set ${ns}::reply($id) [list error "pvrd: $why"] }
    }
    set ${ns}::wake disconnected
}

# Renders and TINs of the session not finished yet (no request to pvrd): for
# event-driven clients such as the GUI's interactive view.
proc ::pvr::pending {session} {
    set ns [SessionNamespace $session]
    return [dict size [set ${ns}::renders]]
}

# The last image a session received, as RGB8 bytes (for callbacks that want pixels).
proc ::pvr::last_image {session} {
    set ns [SessionNamespace $session]
    if {![info exists ${ns}::lastImage]} { ::pvr::Fail STATE "$session has received no image yet" }
    return [::pvr::wire::image rgb [set ${ns}::lastImage]]
}

# Turns a stream saved with `image file F` into image files, one per frame.
proc ::pvr::stream_to_images {stream pattern} {
    set f [open $stream rb]
    set data [read $f]
    close $f
    set decoder [::pvr::wire::decoder]
    set count 0
    try {
        foreach frame [$decoder feed $data] {
            lassign $frame type id flags payload
            if {$type ne "IMAGE"} continue
            ::pvr::wire::image save $payload [format $pattern $count]
            incr count
        }
        $decoder finish
    } finally {
        rename $decoder {}
    }
    return $count
}
