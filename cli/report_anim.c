/* SPDX-License-Identifier: MIT */
/* The report's animation of the leap and the first wing beats: an inline
 * SVG side view that follows the vehicle, a front view of the wings, the
 * frames as a JSON-like array and a few lines of JavaScript that step
 * through them (play/pause and a slider). The first frame is drawn when the
 * page loads, so the page is meaningful without playing it. */
#include <math.h>
#include <stdio.h>

#include "report.h"

/* The scene: side view 640 x 360 px at 1 px = 1 mm, front view 300 x 220 px.
 * Side view: the wing is drawn as its root chord at the hinge (along the body
 * axis) and its tip raised by (b/2) sin(beta) normal to the body axis. */
static const char k_anim_svg[] =
    "<div class=\"anim\" id=\"anim\">\n<div>\n"
    "<svg id=\"anim-side\" width=\"640\" height=\"360\" viewBox=\"0 0 640 360\" "
    "role=\"img\" aria-label=\"side view of the vehicle\">\n"
    "<rect x=\"0\" y=\"0\" width=\"640\" height=\"360\" fill=\"#f3f7fc\"/>\n"
    "<rect id=\"anim-soil\" x=\"0\" y=\"360\" width=\"640\" height=\"0\" fill=\"#e4ddd0\"/>\n"
    "<g id=\"anim-ticks\" stroke=\"#8a7f6c\" stroke-width=\"1\"></g>\n"
    "<polyline id=\"anim-path\" fill=\"none\" stroke=\"#0b5cad\" stroke-width=\"1.5\" "
    "stroke-dasharray=\"5 4\" points=\"\"/>\n"
    "<polyline id=\"anim-leg\" fill=\"none\" stroke=\"#374151\" stroke-width=\"3\" "
    "stroke-linejoin=\"round\" points=\"\"/>\n"
    "<ellipse id=\"anim-body\" cx=\"0\" cy=\"0\" rx=\"55\" ry=\"13\" fill=\"#c2252d\" "
    "fill-opacity=\"0.85\"/>\n"
    "<polygon id=\"anim-wing\" points=\"\" fill=\"#1a7f37\" fill-opacity=\"0.55\" "
    "stroke=\"#1a7f37\" stroke-width=\"1.5\" stroke-linejoin=\"round\"/>\n"
    "<text id=\"anim-time\" x=\"12\" y=\"24\" font-size=\"15\" fill=\"#1d2433\">t = 0</text>\n"
    "<text x=\"628\" y=\"24\" font-size=\"12\" fill=\"#5b6475\" text-anchor=\"end\">side view, "
    "1 px = 1 mm</text>\n"
    "</svg>\n"
    "<div class=\"ctl\"><button id=\"anim-play\" type=\"button\">Pause</button> "
    "<input id=\"anim-slider\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" "
    "style=\"width:420px;vertical-align:middle\" aria-label=\"frame\"> "
    "<span id=\"anim-label\"></span></div>\n</div>\n"
    "<svg id=\"anim-front\" width=\"300\" height=\"220\" viewBox=\"-150 -110 300 220\" "
    "role=\"img\" aria-label=\"front view of the wings\">\n"
    "<rect x=\"-150\" y=\"-110\" width=\"300\" height=\"220\" fill=\"#f3f7fc\"/>\n"
    "<line x1=\"-150\" y1=\"0\" x2=\"150\" y2=\"0\" stroke=\"#d9dee7\" stroke-dasharray=\"4 4\"/>\n"
    "<line id=\"anim-wl\" x1=\"0\" y1=\"0\" x2=\"0\" y2=\"0\" stroke=\"#1a7f37\" "
    "stroke-width=\"5\" stroke-linecap=\"round\"/>\n"
    "<line id=\"anim-wr\" x1=\"0\" y1=\"0\" x2=\"0\" y2=\"0\" stroke=\"#1a7f37\" "
    "stroke-width=\"5\" stroke-linecap=\"round\"/>\n"
    "<circle cx=\"0\" cy=\"0\" r=\"12\" fill=\"#c2252d\" fill-opacity=\"0.85\"/>\n"
    "<text x=\"0\" y=\"100\" font-size=\"12\" fill=\"#5b6475\" text-anchor=\"middle\">front "
    "view: flapping angle <tspan id=\"anim-beta\">0</tspan> deg</text>\n"
    "</svg>\n</div>\n";

/* Draws frame i; plays at 20 frames per second, loops, scrubs with the slider. */
static const char k_anim_js[] =
    "(function(){var A=window.LF_ANIM;if(!A||!A.t.length)return;\n"
    "var S=1000,W=640,H=360,n=A.t.length,i=0,playing=true,last=0;\n"
    "function el(id){return document.getElementById(id);}\n"
    "var leg=el('anim-leg'),body=el('anim-body'),wing=el('anim-wing'),path=el('anim-path'),"
    "ticks=el('anim-ticks'),soil=el('anim-soil'),tl=el('anim-time'),lab=el('anim-label'),"
    "sl=el('anim-slider'),btn=el('anim-play'),wl=el('anim-wl'),wr=el('anim-wr'),"
    "bt=el('anim-beta');\n"
    "sl.max=String(n-1);\n"
    "function draw(k){var cx=A.x[k],cz=Math.max(A.z[k],0.15);\n"
    "function sx(x){return (W/2+(x-cx)*S).toFixed(1);}function sy(z){return "
    "(H/2-(z-cz)*S).toFixed(1);}\n"
    "var p=[];for(var j=0;j<A.lx[k].length;j++){p.push(sx(A.lx[k][j])+','+sy(A.lz[k][j]));}"
    "leg.setAttribute('points',p.join(' '));\n"
    "var deg=-A.p[k]*180/Math.PI;body.setAttribute('transform','translate('+sx(A.x[k])+','+"
    "sy(A.z[k])+') rotate('+deg.toFixed(2)+')');\n"
    "var c=Math.cos(A.p[k]),s=Math.sin(A.p[k]);var hx=A.x[k]+c*A.hx+s*A.hz,hz=A.z[k]+s*A.hx-"
    "c*A.hz;var up=0.5*A.span*Math.sin(A.b[k]),ch=A.chord;\n"
    "function P(f,u){return sx(hx+c*f-s*u)+','+sy(hz+s*f+c*u);}\n"
    "wing.setAttribute('points',[P(0,0),P(-ch,0),P(-0.65*ch,up),P(-0.35*ch,up)].join(' '));\n"
    "var q=[];for(var m=0;m<=k;m++){q.push(sx(A.x[m])+','+sy(A.z[m]));}path.setAttribute("
    "'points',q.join(' '));\n"
    "var g=parseFloat(sy(0));soil.setAttribute('y',String(Math.min(g,H)));soil.setAttribute("
    "'height',String(Math.max(0,H-g)));\n"
    "while(ticks.firstChild)ticks.removeChild(ticks.firstChild);if(g<H){var x0=Math.ceil((cx-"
    "W/2/S)*10)/10;for(var x=x0;x<cx+W/2/S;x+=0.1){var t=document.createElementNS("
    "'http://www.w3.org/2000/svg','line');t.setAttribute('x1',sx(x));t.setAttribute('x2',"
    "sx(x));t.setAttribute('y1',String(g));t.setAttribute('y2',String(g+8));"
    "ticks.appendChild(t);}}\n"
    "var F=120/(0.5*A.span),b=A.b[k],r=12;wr.setAttribute('x1',String(r));wr.setAttribute("
    "'y1','0');wr.setAttribute('x2',(r+F*0.5*A.span*Math.cos(b)).toFixed(1));"
    "wr.setAttribute('y2',(-F*0.5*A.span*Math.sin(b)).toFixed(1));\n"
    "wl.setAttribute('x1',String(-r));wl.setAttribute('y1','0');wl.setAttribute('x2',(-r-F*0.5*"
    "A.span*Math.cos(b)).toFixed(1));wl.setAttribute('y2',(-F*0.5*A.span*Math.sin(b))"
    ".toFixed(1));\n"
    "bt.textContent=(b*180/Math.PI).toFixed(1);\n"
    "tl.textContent='t = '+A.t[k].toFixed(3)+' s, '+(A.ph[k]?'in the air':'stance');\n"
    "lab.textContent='frame '+(k+1)+' of '+n;sl.value=String(k);}\n"
    "function tick(ts){if(playing&&ts-last>50){last=ts;i=(i+1)%n;draw(i);}"
    "window.requestAnimationFrame(tick);}\n"
    "btn.addEventListener('click',function(){playing=!playing;btn.textContent=playing?"
    "'Pause':'Play';});\n"
    "sl.addEventListener('input',function(){playing=false;btn.textContent='Play';"
    "i=parseInt(sl.value,10)||0;draw(i);});\n"
    "draw(0);document.getElementById('anim').setAttribute('data-frames',String(n));\n"
    "window.requestAnimationFrame(tick);})();\n";

static void put_array(cli_rep_buf *b, const char *name, const cli_rep_anim_frame *f, int n,
                      int what)
{
    cli_rep_printf(b, "%s:[", name);
    for (int i = 0; i < n; i++) {
        double v = what == 0   ? f[i].t_s
                   : what == 1 ? f[i].x_m
                   : what == 2 ? f[i].z_m
                   : what == 3 ? f[i].pitch_rad
                               : f[i].beta_rad;
        cli_rep_printf(b, "%s%.6g", i ? "," : "", isfinite(v) ? v : 0.0);
    }
    cli_rep_puts(b, "],\n");
}

static void put_leg(cli_rep_buf *b, const char *name, const cli_rep_anim_frame *f, int n, int zaxis)
{
    cli_rep_printf(b, "%s:[", name);
    for (int i = 0; i < n; i++) {
        cli_rep_puts(b, i ? ",[" : "[");
        for (int k = 0; k < CLI_REP_ANIM_NPTS; k++) {
            double v = zaxis ? f[i].leg_z_m[k] : f[i].leg_x_m[k];
            cli_rep_printf(b, "%s%.6g", k ? "," : "", isfinite(v) ? v : 0.0);
        }
        cli_rep_puts(b, "]");
    }
    cli_rep_puts(b, "],\n");
}

void cli_rep_anim_write(cli_report *r, const cli_rep_anim_frame *f, int n, double span_m,
                        double root_chord_m, double hinge_x_m, double hinge_z_m,
                        const char *caption)
{
    if (n < 1) {
        cli_rep_notice(r, "fail", "No animation frames.");
        return;
    }
    cli_rep_buf *b = &r->body;
    cli_rep_puts(b, "<figure class=\"animfig\">\n");
    cli_rep_puts(b, k_anim_svg);
    cli_rep_puts(b, "<figcaption>");
    cli_rep_esc(b, caption);
    cli_rep_puts(b, "</figcaption>\n</figure>\n<script>\nwindow.LF_ANIM={\n");
    put_array(b, "t", f, n, 0);
    put_array(b, "x", f, n, 1);
    put_array(b, "z", f, n, 2);
    put_array(b, "p", f, n, 3);
    put_array(b, "b", f, n, 4);
    put_leg(b, "lx", f, n, 0);
    put_leg(b, "lz", f, n, 1);
    cli_rep_puts(b, "ph:[");
    for (int i = 0; i < n; i++) {
        cli_rep_printf(b, "%s%d", i ? "," : "", f[i].phase);
    }
    /* hinge in body axes: x forward, FRD z down */
    cli_rep_printf(b, "],\nspan:%.6g,chord:%.6g,hx:%.6g,hz:%.6g};\n", span_m, root_chord_m,
                   hinge_x_m, hinge_z_m);
    cli_rep_puts(b, k_anim_js);
    cli_rep_puts(b, "</script>\n");
}
