# The pvr package: pvr_session objects that drive a PVR renderer through pvrd.
package ifneeded pvr 1.0 [list ::apply {dir {
    load [file join $dir libpvrtcl[info sharedlibextension]] Pvrtcl
    source [file join $dir session.tcl]
    package provide pvr 1.0
}} $dir]
